// help.h: `borenav help TOPIC` for the topics that are not subcommands
// (a subcommand's help is its own --help; main.cpp dispatches to it).
// The same text is in docs/cli.md and the manual page docs/borenav.1.
#ifndef BN_CLI_HELP_H
#define BN_CLI_HELP_H

#include <cstdio>

namespace bn {

// Prints the topic to f and returns true; false when there is no such topic.
bool help_topic(const char *topic, std::FILE *f);

// Prints the list of topics ("  formats     the file formats" lines).
void help_topics(std::FILE *f);

}  // namespace bn
#endif

// version_info.cpp: build information printed by `borenav --version`.
#include "borenav/bn_config.h"

namespace bn {
// the real type the core was built with, for --version and the output headers
const char *real_type_name() { return BN_REAL_IS_FLOAT ? "float" : "double"; }
}  // namespace bn

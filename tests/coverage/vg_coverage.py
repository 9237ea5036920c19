#!/usr/bin/env python3
"""vg_coverage.py: how much of what the suite executes runs under memcheck.

  cmake -S . -B build/cov -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_FLAGS="--coverage -O0" \\
        -DCMAKE_CXX_FLAGS="--coverage -O0" -DCMAKE_EXE_LINKER_FLAGS=--coverage
  cmake --build build/cov -j2
  python3 tests/coverage/vg_coverage.py build/cov

Runs the tests of .ci/run's vg_tests (the memcheck phase's list), then the
whole suite (label soak left out, as in that phase), each from zeroed gcov
counters, and prints the lines of src/ and cli/ that the suite executes and
the memcheck list does not, per file (docs/reliability.md, "Tools").
Needs gcc's gcov (--json-format, gcc 9 or later); about 4 min.
"""
import json
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def zero(build):
    for dp, _, fn in os.walk(build):
        for f in fn:
            if f.endswith('.gcda'):
                os.remove(os.path.join(dp, f))


def executed(build):
    """{file: set of executed line numbers} for src/ and cli/, from the .gcda files."""
    hit = {}
    for dp, _, fn in os.walk(build):
        for f in fn:
            if not f.endswith('.gcda'):
                continue
            r = subprocess.run(['gcov', '--json-format', '--stdout', '-o', dp, os.path.join(dp, f)],
                               capture_output=True, text=True, cwd=dp, check=False)
            for chunk in r.stdout.splitlines():
                if not chunk.strip():
                    continue
                d = json.loads(chunk)
                for fi in d.get('files', []):
                    name = os.path.normpath(os.path.join(d.get('current_working_directory', ''),
                                                         fi['file']))
                    rel = os.path.relpath(name, ROOT)
                    if not (rel.startswith('src' + os.sep) or rel.startswith('cli' + os.sep)):
                        continue
                    s = hit.setdefault(rel, set())
                    s.update(ln['line_number'] for ln in fi['lines'] if ln['count'] > 0)
    return hit


def ctest(build, *args):
    env = dict(os.environ, FOLLOW_WAIT_S='1')
    r = subprocess.run(['ctest', '--test-dir', build, '-j2'] + list(args), env=env,
                       capture_output=True, text=True, check=False)
    summary = [ln for ln in r.stdout.splitlines() if 'tests passed' in ln]
    print('  ctest %s: %s' % (args[0], summary[0] if summary else 'no summary (rc %d)' % r.returncode))


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    build = os.path.abspath(sys.argv[1])
    ci = open(os.path.join(ROOT, '.ci', 'run')).read()
    m = re.search(r"^vg_tests='(.*)'$", ci, re.M)
    if not m:
        sys.exit('.ci/run: no vg_tests line')
    zero(build)
    ctest(build, '-R', m.group(1))
    vg = executed(build)
    zero(build)
    ctest(build, '-LE', 'soak')
    full = executed(build)
    n_full = sum(len(v) for v in full.values())
    n_vg = sum(len(v & vg.get(k, set())) for k, v in full.items())
    print('lines of src/ and cli/ the suite executes: %d; under the memcheck list: %d (%.2f %%)'
          % (n_full, n_vg, 100.0 * n_vg / max(n_full, 1)))
    for k in sorted(full, key=lambda k: -len(full[k] - vg.get(k, set()))):
        miss = sorted(full[k] - vg.get(k, set()))
        if miss:
            print('  %s: %d lines not under memcheck: %s' % (k, len(miss), miss[:20]))


if __name__ == '__main__':
    main()

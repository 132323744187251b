#!/usr/bin/env bash
# tools/windows/run.sh CMD...: runs CMD in the Windows toolchain's chroot (tools/windows/setup.sh),
# with the repository at /src as the working folder; stdin, stdout, stderr and the exit status
# pass through. For example (what tests/test_windows.py does):
#
#   tools/windows/run.sh x86_64-w64-mingw32-objdump -p target/win/x86_64-pc-windows-gnu/release/abs.dll
#   tools/windows/run.sh env WINEDEBUG=-all /usr/lib/wine/wine64 target/win-test/harness.exe < script
set -euo pipefail
cd "$(dirname "$0")/../.."
ROOT=$(pwd)
. tools/windows/env.sh
(($#)) || { echo "usage: tools/windows/run.sh CMD [ARG...]" >&2; exit 2; }
[[ -f $WIN_CHROOT/.packages-done ]] || {
    echo "tools/windows/run.sh: no Windows toolchain in $WIN_CHROOT: run tools/windows/setup.sh (./build.sh does)" >&2
    exit 1
}
win_chroot "$@"

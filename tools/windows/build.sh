#!/usr/bin/env bash
# tools/windows/build.sh [--target-dir DIR] [--clean PKG]... PKG...: builds the crates PKG with
# their `export` feature (the fmi2* functions) for x86_64-pc-windows-gnu in the Windows
# toolchain's chroot (tools/windows/setup.sh), release, into DIR (default target/win, a folder
# of the repository) as DIR/x86_64-pc-windows-gnu/release/<lib>.dll. The first build also builds
# the standard library from rust-src (part of the first build's 6 minutes on 2 cores shared with
# other work); later builds reuse it.
# --clean PKG first removes PKG's own build output (for a rebuild, tests/test_windows.py).
set -euo pipefail
cd "$(dirname "$0")/../.."
ROOT=$(pwd)
. tools/windows/env.sh
clean=() pkgs=()
while (($#)); do
    case $1 in
        --target-dir) WIN_TARGET_DIR=${2:?--target-dir needs a folder}; shift 2 ;;
        --clean) clean+=(-p "${2:?--clean needs a crate}"); shift 2 ;;
        -*) echo "tools/windows/build.sh: unknown option $1" >&2; exit 2 ;;
        *) pkgs+=("$1"); shift ;;
    esac
done
((${#pkgs[@]})) || { echo "usage: tools/windows/build.sh [--target-dir DIR] [--clean PKG]... PKG..." >&2; exit 2; }
[[ $WIN_TARGET_DIR != /* && $WIN_TARGET_DIR != *..* ]] \
    || { echo "tools/windows/build.sh: --target-dir must be a folder inside the repository" >&2; exit 2; }
[[ -f $WIN_CHROOT/.packages-done && -f $WIN_VENDOR/.vendor-done ]] \
    || { echo "tools/windows/build.sh: no Windows toolchain: run tools/windows/setup.sh first" >&2; exit 1; }
if ((${#clean[@]})); then
    win_cargo clean --release "${clean[@]}"
fi
args=() feats=()
for p in "${pkgs[@]}"; do args+=(-p "$p"); feats+=("$p/export"); done
win_cargo build --release --locked "${args[@]}" --features "$(IFS=,; echo "${feats[*]}")"

# Sourced by build.sh and tools/windows/*.sh: where the Windows (win64) toolchain lives and how it
# is called. ROOT must be the repository root.
#
# The DLLs are built for x86_64-pc-windows-gnu in a Debian trixie chroot (tools/windows/setup.sh):
# its rustc-web and cargo-web 1.96 with rust-web-src (the standard library's sources, at
# /usr/lib/rustlib/src/rust/library), from which cargo's -Zbuild-std builds the Windows standard
# library, its mingw-w64 gcc 14 as the linker, and its Wine 10, in which tests/test_windows.py
# runs the DLLs. rustc-web is Debian's newer Rust in trixie itself (kept recent for the browsers),
# a release from the host's (1.95) where trixie's plain rustc is 1.85 (too old for crates that
# crash.dll linked when it still had the `fmi` importer crate); it conflicts with rustc, so the
# chroot has this one only. Debian's packages are the only toolchain source here:
# rustup cannot fetch a Windows standard library, bookworm's libstd-rust-dev-windows is Rust 1.63,
# and bookworm's Wine 8 lacks bcryptprimitives.dll, which Rust's std for Windows imports.
WIN_TRIPLE=x86_64-pc-windows-gnu
WIN_SUITE=trixie
WIN_CHROOT="${WIN_CHROOT:-$ROOT/build/win-chroot}"   # about 3 GB; build/ is not committed
WIN_VENDOR="$ROOT/build/win-vendor"                 # the crates, vendored on the host
# The chroot's packages; a change of this list makes setup.sh install again. libclang (the
# library and its C headers, not clang itself) is for bindgen in fmi-sys's build script, which
# crash.dll links through crashsim's engine (WIN_LIBCLANG: where it is).
WIN_LLVM=19
WIN_CHROOT_PACKAGES=(rustc-web cargo-web rust-web-src gcc-mingw-w64-x86-64 binutils-mingw-w64-x86-64 wine64 ca-certificates
    "libclang1-$WIN_LLVM" "libclang-common-$WIN_LLVM-dev")
WIN_LIBCLANG=/usr/lib/llvm-$WIN_LLVM/lib
# clang's own headers (stddef.h, mm_malloc.h, ...), which mingw's headers include: libclang looks
# for them beside the file its symlink resolves to, where Debian does not put them.
WIN_CLANG_RESOURCE=$WIN_LIBCLANG/clang/$WIN_LLVM
# The Windows build's target folder, inside the repository (seen as /src in the chroot).
WIN_TARGET_DIR=target/win
WIN_OUT="$WIN_TARGET_DIR/$WIN_TRIPLE/release"

# win_chroot CMD...: CMD in the chroot as root, with the repository bound at /src (cwd /src),
# /proc and /dev mounted, in a mount namespace of its own, so that no mount outlives the command.
win_chroot() {
    unshare --mount --fork -- /bin/sh -ec '
        c=$1; r=$2; shift 2
        mount --make-rprivate /
        mkdir -p "$c/src"
        mount --bind "$r" "$c/src"
        mount -t proc proc "$c/proc"
        mount --rbind /dev "$c/dev"
        exec chroot "$c" /usr/bin/env -i PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin HOME=/root \
            LANG=C.UTF-8 /bin/sh -ec "cd /src; exec \"\$@\"" sh "$@"' \
        sh "$WIN_CHROOT" "$ROOT" "$@"
}

# win_cargo ARGS...: the chroot's cargo for the Windows target, offline on the vendored crates,
# with the standard library built from rust-src (-Zbuild-std; RUSTC_BOOTSTRAP lets the stable
# cargo take the flag). `--no-insert-timestamp`: no link time in the PE header, so that a rebuild
# gives byte-identical DLLs; `-L native=...`: where rsbegin.o and rsend.o are (setup.sh).
win_cargo() {
    win_chroot env RUSTC_BOOTSTRAP=1 CARGO_HOME=/src/build/win-cargo-home LIBCLANG_PATH="$WIN_LIBCLANG" \
        BINDGEN_EXTRA_CLANG_ARGS_x86_64_pc_windows_gnu="-resource-dir=$WIN_CLANG_RESOURCE" \
        CARGO_TARGET_DIR="/src/$WIN_TARGET_DIR" \
        CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER=x86_64-w64-mingw32-gcc \
        CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUSTFLAGS="-C link-arg=-Wl,--no-insert-timestamp -L native=/opt/rtstartup" \
        cargo "$@" --offline --target "$WIN_TRIPLE" -Zbuild-std=std,panic_unwind
}

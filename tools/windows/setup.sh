#!/usr/bin/env bash
# Makes the Windows (win64) toolchain, idempotently: a second run only checks and reuses.
#
#   1. Debian's debootstrap on the host (apt-get);
#   2. a Debian trixie chroot in build/win-chroot (debootstrap --variant=minbase, from the mirror
#      apt uses, WIN_MIRROR to override) with rustc-web, cargo-web, rust-web-src, mingw-w64,
#      wine64 and libclang (bindgen)
#      (tools/windows/env.sh: WIN_CHROOT_PACKAGES; a changed list installs again);
#   3. rsbegin.o and rsend.o, which the windows-gnu link line names and -Zbuild-std does not
#      build, compiled from rust-src's library/rtstartup into the chroot's /opt/rtstartup;
#   4. every crate the Windows build needs, the workspace's (Cargo.lock) and the standard
#      library's own (rust-src's library/Cargo.lock), vendored by the host's cargo into
#      build/win-vendor (the chroot's cargo cannot reach the registry: its TLS fails), again only
#      when a lock file changed.
#
# Figures on 2 cores: steps 1-3 about 4 minutes the first time (about 0.5 GB of packages, 3 GB in
# the chroot), step 4 about 10 s from the host's cargo cache; a second run about 1 s.
set -euo pipefail
cd "$(dirname "$0")/../.."
ROOT=$(pwd)
. tools/windows/env.sh
log() { printf '\n==> %s\n' "$*"; }
sudo=""
[[ $(id -u) -ne 0 ]] && sudo="sudo"

# 1. debootstrap
if ! command -v debootstrap >/dev/null; then
    log "installing Debian package debootstrap (the Windows toolchain's chroot)"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends debootstrap >/dev/null
fi

# 2. the chroot and its packages
if [[ ! -f $WIN_CHROOT/.debootstrap-done ]]; then
    mirror=${WIN_MIRROR:-}
    if [[ -z $mirror ]]; then
        # The mirror of the host's own Debian sources (deb822 or one-line format).
        mirror=$(grep -hoE '(https?://[^ ]+/debian)/?( |$)' /etc/apt/sources.list.d/*.sources \
            /etc/apt/sources.list 2>/dev/null | head -n1 | tr -d ' ' || true)
        mirror=${mirror:-http://deb.debian.org/debian}
    fi
    log "making the Debian $WIN_SUITE chroot $WIN_CHROOT (debootstrap from $mirror)"
    $sudo rm -rf "$WIN_CHROOT"
    mkdir -p "$(dirname "$WIN_CHROOT")"
    $sudo debootstrap --variant=minbase "$WIN_SUITE" "$WIN_CHROOT" "$mirror" >"$WIN_CHROOT.log" 2>&1 || {
        tail -n 20 "$WIN_CHROOT.log" >&2
        echo "tools/windows/setup.sh: debootstrap failed (full log: $WIN_CHROOT.log)" >&2
        exit 1
    }
    touch "$WIN_CHROOT/.debootstrap-done"
fi
wanted="${WIN_CHROOT_PACKAGES[*]}"
if [[ $(cat "$WIN_CHROOT/.packages-done" 2>/dev/null) != "$wanted" ]]; then
    log "installing in the chroot: $wanted"
    # dpkg --configure -a first: an install stopped half-way (a build that was stopped) goes on.
    win_chroot sh -ec "dpkg --configure -a
        apt-get update -qq
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $wanted >/dev/null
        DEBIAN_FRONTEND=noninteractive apt-get autoremove -y -qq --purge >/dev/null
        apt-get clean"
    # A changed toolchain compiles rsbegin.o and rsend.o again (step 3).
    rm -rf "$WIN_CHROOT/opt/rtstartup"
    echo "$wanted" > "$WIN_CHROOT/.packages-done"
fi

# 3. rsbegin.o, rsend.o
if [[ ! -f $WIN_CHROOT/opt/rtstartup/rsend.o ]]; then
    log "compiling rsbegin.o and rsend.o from rust-src (library/rtstartup)"
    win_chroot sh -ec "mkdir -p /opt/rtstartup
        for f in rsbegin rsend; do
            RUSTC_BOOTSTRAP=1 rustc --target $WIN_TRIPLE --emit=obj -C panic=abort -O \
                -o /opt/rtstartup/\$f.o /usr/lib/rustlib/src/rust/library/rtstartup/\$f.rs
        done"
fi

# 4. the vendored crates
library=$WIN_CHROOT/usr/lib/rustlib/src/rust/library
stamp=$(cat Cargo.lock "$library/Cargo.lock" | sha256sum | cut -c1-16)
if [[ $(cat "$WIN_VENDOR/.vendor-done" 2>/dev/null) != "$stamp" ]]; then
    log "vendoring the crates of Cargo.lock and of the standard library into $WIN_VENDOR"
    rm -rf "$WIN_VENDOR"
    RUSTC_BOOTSTRAP=1 cargo vendor --locked --versioned-dirs -q --sync "$library/Cargo.toml" \
        "$WIN_VENDOR" >/dev/null
    mkdir -p build/win-cargo-home
    cat > build/win-cargo-home/config.toml <<TOML
# Written by tools/windows/setup.sh: the chroot's cargo takes every crate from build/win-vendor.
[source.crates-io]
replace-with = "vendored-sources"
[source.vendored-sources]
directory = "/src/build/win-vendor"
TOML
    echo "$stamp" > "$WIN_VENDOR/.vendor-done"
fi

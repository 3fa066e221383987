#!/bin/sh
# deb.sh [BUILD]: the Debian package, for real. Builds gfxlab_VERSION_ARCH.deb
# in BUILD (default build/; configure it with -DCMAKE_INSTALL_PREFIX=/usr)
# with cpack, checks it with lintian (errors fail, warnings are printed),
# then installs it with apt into a clean Debian root made by debootstrap
# and runs there gfxlab --version, an example and a sample image loaded by
# name (also under --sandbox), and gfxcc: a Turbo C program when a compiler
# is installed, else the message that it cannot run one. The debootstrap
# root is made once and kept in BUILD/deb-root/base (about 200 MB, a few
# minutes to make); each run installs into a fresh overlay on it (a copy
# where overlayfs cannot be mounted). Where no root can be made (no
# network, not root), the package is unpacked with dpkg into a scratch
# root instead and its programs run from there. Either way the package's
# manual pages must render with man -l without a warning.
#
# apt installs the package's Depends only (--no-install-recommends): they
# alone must bring what gfxlab needs, and the install takes seconds, not
# the minute and more that the compilers it recommends take to unpack.
# GFX_DEB_RECOMMENDS=1 installs the Recommends too (gcc, g++, libc6-dev,
# bubblewrap: what `apt install` gives a user), and a Turbo C program is
# compiled and run in the root.
#
# GFX_DEB_MIRROR (default http://deb.debian.org/debian) and GFX_DEB_SUITE
# (default: this machine's Debian codename) say what debootstrap installs;
# GFX_DEB_ROOT=dpkg skips the root and takes the dpkg way.
set -eu
ROOT=$(cd "$(dirname "$0")/.." && pwd)
GFX_BUILD=$(cd "${1:-$ROOT/build}" && pwd)
export GFX_BUILD
. "$ROOT/tools/setup.sh"
need_pkgs lintian lintian  debootstrap debootstrap  man-db man

prefix=$(sed -n 's/^CMAKE_INSTALL_PREFIX:PATH=//p' "$GFX_BUILD/CMakeCache.txt")
[ "$prefix" = /usr ] || echo "deb.sh: note: $GFX_BUILD is configured for $prefix, not /usr" >&2

echo "== cpack: the .deb"
cd "$GFX_BUILD"
rm -f gfxlab_*.deb
cpack -G DEB > cpack.log 2>&1 || { cat cpack.log; exit 1; }
deb=$(ls "$GFX_BUILD"/gfxlab_*.deb)
dpkg-deb --field "$deb" Package Version Depends Recommends
dpkg-deb --contents "$deb" | awk '{print $6, $7, $8}' > deb-contents.txt
echo "$(wc -l < deb-contents.txt) entries (deb-contents.txt)"

echo "== lintian"
lintian --info "$deb" > lintian.txt 2>&1 || true
grep -E '^[EWX]:' lintian.txt || echo "(nothing)"
if grep -q '^E:' lintian.txt; then
    echo "deb.sh: lintian found errors" >&2
    exit 1
fi

# What the installed programs must do, run inside the root (or on the
# unpacked package): deb-check.sh PREFIX.
cat > "$GFX_BUILD/deb-check.sh" <<'CHECK'
set -eu
bin=$1/bin share=$1/share
cd /tmp && rm -rf gfxlab-check && mkdir gfxlab-check && cd gfxlab-check
"$bin/gfxlab" --version
"$bin/gfxlab" -q "$share/gfxlab/examples/lab01_shapes.gfx" -o o
"$bin/gfxlab" -q -e 'canvas(30, 20); image(load("coffee.png"), fit: "cover")' -o o
mkdir sb && printf 'canvas(30, 20)\nimage(load("astronaut.png"), fit: "cover")\nsave("a.png")\n' > sb/s.gfx
"$bin/gfxlab" -q --sandbox sb/s.gfx -o sb/out
for f in o/lab01_shapes.png o/out.png sb/out/a.png; do
    [ -s "$f" ] || { echo "check: nothing in $f"; exit 1; }
done
echo "check: lab01_shapes.png; sample images loaded by name, also under --sandbox"
printf '#include <graphics.h>\nint main(void)\n{\n    int d = DETECT, m;\n    initgraph(&d, &m, "");\n    circle(50, 50, 20);\n    getch();\n    closegraph();\n    return 0;\n}\n' > t.c
if command -v gcc > /dev/null; then
    "$bin/gfxcc" --run t.c -o o/cc
    [ -s o/cc/t.png ] || { echo "check: gfxcc --run wrote no t.png"; exit 1; }
    echo "check: a Turbo C program compiled and run by gfxcc (t.png)"
else
    rc=0
    "$bin/gfxcc" --run t.c -o o/cc 2> cc.err || rc=$?
    grep -q "cannot run gcc" cc.err && [ "$rc" -ne 0 ] ||
        { echo "check: gfxcc without gcc exited $rc:"; cat cc.err; exit 1; }
    echo "check: no compiler installed, and gfxcc says so: $(head -n 1 cc.err)"
fi
CHECK

echo "== a clean Debian root (debootstrap, kept in $GFX_BUILD/deb-root/base)"
suite=${GFX_DEB_SUITE:-$(. /etc/os-release && echo "${VERSION_CODENAME:-bookworm}")}
mirror=${GFX_DEB_MIRROR:-http://deb.debian.org/debian}
base=$GFX_BUILD/deb-root/base
if [ "${GFX_DEB_ROOT:-}" = dpkg ]; then
    base=/nonexistent
elif [ ! -x "$base/usr/bin/apt-get" ] && [ "$(id -u)" -eq 0 ]; then
    rm -rf "$base.tmp"
    if debootstrap --variant=minbase "$suite" "$base.tmp" "$mirror" > "$GFX_BUILD/deb-root.log" 2>&1; then
        mv "$base.tmp" "$base"
    else
        tail -n 5 "$GFX_BUILD/deb-root.log"
        rm -rf "$base.tmp"
    fi
fi
if [ -x "$base/usr/bin/apt-get" ] && unshare -m true 2>/dev/null; then
    test=$GFX_BUILD/deb-root/test
    rm -rf "$test"
    mkdir -p "$test/upper" "$test/work" "$test/root"
    # a fresh root on top of the clean one; a copy where overlayfs is refused
    setup="mount -t overlay overlay -o 'lowerdir=$base,upperdir=$test/upper,workdir=$test/work' '$test/root'"
    unshare -m sh -c "$setup" 2>/dev/null || { rmdir "$test/root"; cp -a "$base" "$test/root"; setup=true; }
    recommends=--no-install-recommends
    [ "${GFX_DEB_RECOMMENDS:-0}" = 1 ] && recommends=--install-recommends
    # the machine's downloaded packages serve the root too
    unshare -m sh -c "
        set -e
        $setup
        r='$test/root'
        cp '$deb' \$r/tmp/
        cp '$GFX_BUILD/deb-check.sh' \$r/tmp/check.sh
        cp /etc/resolv.conf \$r/etc/resolv.conf 2>/dev/null || true
        echo force-unsafe-io > \$r/etc/dpkg/dpkg.cfg.d/gfxlab-test-unsafe-io
        mount --bind /proc \$r/proc
        mount --bind /dev \$r/dev
        mount --bind /var/cache/apt/archives \$r/var/cache/apt/archives
        export DEBIAN_FRONTEND=noninteractive LC_ALL=C.UTF-8 PATH=/usr/sbin:/usr/bin:/sbin:/bin
        chroot \$r apt-get update -qq
        chroot \$r apt-get install $recommends -y -qq '/tmp/$(basename "$deb")' > '$GFX_BUILD/deb-install.log' 2>&1 ||
            { cat '$GFX_BUILD/deb-install.log'; exit 1; }
        grep -E '^Setting up gfxlab' '$GFX_BUILD/deb-install.log'
        echo \"installed with apt-get install $recommends: \$(grep -c '^Setting up' '$GFX_BUILD/deb-install.log') packages\"
        chroot \$r sh /tmp/check.sh /usr
    "
    rm -rf "$test"
    echo "ok: the package installs with apt in a clean $suite root and runs"
else
    echo "== no Debian root (GFX_DEB_ROOT=dpkg, or none could be made): the package unpacked with dpkg into a scratch root"
    scratch=$GFX_BUILD/deb-root/dpkg
    rm -rf "$scratch"
    mkdir -p "$scratch"
    dpkg-deb -x "$deb" "$scratch"
    sh "$GFX_BUILD/deb-check.sh" "$scratch/usr"
    rm -rf "$scratch"
    echo "ok: the unpacked package runs (not installed with apt: GFX_DEB_ROOT=dpkg, or no root could be made)"
fi

echo "== the package's manual pages (man -l --warnings)"
pages=$GFX_BUILD/deb-root/man
rm -rf "$pages" && mkdir -p "$pages"
dpkg-deb --fsys-tarfile "$deb" | tar -x -C "$pages" ./usr/share/man
for page in gfxlab gfxcc; do
    MANWIDTH=80 man --warnings -l "$pages/usr/share/man/man1/$page.1.gz" 2>&1 >/dev/null |
        grep . && { echo "deb.sh: man warns about $page.1" >&2; exit 1; }
done
rm -rf "$pages"
echo "ok: gfxlab.1 and gfxcc.1 render without a warning"

#!/usr/bin/env bash
# Builds the local Docker image swarm-emulator:latest without any container registry:
#   1. debootstrap a Debian 12 (bookworm) minbase root file system from the apt mirror this
#      machine already uses (cached as a tarball under $SWARM_DOCKER_CACHE),
#   2. `docker import` it as swarm-emulator-base:bookworm,
#   3. `docker build --network host` with docker/Dockerfile: apt-get installs the runtime
#      libraries the binaries need (found with ldd + dpkg -S) and build/bin/* is copied to
#      /opt/swarm/bin.
# Exit codes: 0 built (or already up to date), 77 skipped (no Docker daemon reachable or
# startable, or debootstrap impossible), other = real failure.
#
# Usage: docker/build-image.sh [--rebuild-base] [--no-start-daemon]
# Env:   SWARM_IMAGE (default swarm-emulator:latest), SWARM_BASE_IMAGE
#        (swarm-emulator-base:bookworm), SWARM_DOCKER_CACHE (/var/cache/swarm-docker),
#        SWARM_DEBIAN_MIRROR / SWARM_SECURITY_MIRROR (default: read from /etc/apt),
#        SWARM_BIN_DIR (default <repo>/build/bin), SWARM_SKIP_EXIT_CODE (default 77),
#        SWARM_FORCE_BUILD=1 (run docker build even when the image holds these very binaries).
# The image is labelled org.swarm.bin-sum with a hash of the binaries: a second run with the
# same binaries returns at once; with new binaries only the COPY layer is rebuilt.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/.." && pwd)"
IMAGE="${SWARM_IMAGE:-swarm-emulator:latest}"
BASE_IMAGE="${SWARM_BASE_IMAGE:-swarm-emulator-base:bookworm}"
CACHE="${SWARM_DOCKER_CACHE:-/var/cache/swarm-docker}"
BIN_DIR="${SWARM_BIN_DIR:-$repo/build/bin}"
SKIP_RC="${SWARM_SKIP_EXIT_CODE:-77}"
SUITE=bookworm
TARBALL="$CACHE/debian-$SUITE-minbase-amd64.tar"
rebuild_base=0
start_daemon=1
for a in "$@"; do
    case "$a" in
        --rebuild-base) rebuild_base=1 ;;
        --no-start-daemon) start_daemon=0 ;;
        -h|--help) sed -n '2,21p' "$0"; exit 0 ;;
        *) echo "build-image: unknown argument $a" >&2; exit 2 ;;
    esac
done

log() { echo "[build-image] $*"; }
skip() { echo "[build-image] skipped: $*"; exit "$SKIP_RC"; }
die() { echo "[build-image] error: $*" >&2; exit 1; }
t0=$(date +%s)

# --- 0. a Docker daemon -------------------------------------------------------------------
command -v docker >/dev/null 2>&1 || skip "no docker client (apt-get install docker.io)"
if ! timeout 20 docker info >/dev/null 2>&1; then
    if [ "$start_daemon" = 1 ] && [ -x "$here/start-daemon.sh" ]; then
        log "no Docker daemon answers; trying docker/start-daemon.sh"
        set +e; "$here/start-daemon.sh"; rc=$?; set -e
        [ "$rc" = 0 ] || skip "no Docker daemon could be reached or started (start-daemon.sh exit $rc)"
    else
        skip "no Docker daemon answers 'docker info'"
    fi
fi
log "Docker daemon: $(docker info --format '{{.ServerVersion}} storage={{.Driver}}' 2>/dev/null)"

# --- 1. what goes in: the binaries and the Debian packages they link -----------------------
[ -d "$BIN_DIR" ] || die "no binaries folder $BIN_DIR (build the project first)"
bins=()
for f in "$BIN_DIR"/*; do
    [ -f "$f" ] && [ -x "$f" ] || continue
    head -c 4 "$f" | grep -q 'ELF' || continue
    bins+=("$f")
done
[ "${#bins[@]}" -gt 0 ] || die "no executables in $BIN_DIR"
for want in swarm swarm-world swarm-agent swarm-depot; do
    [ -x "$BIN_DIR/$want" ] || log "warning: $BIN_DIR/$want is missing; the image will lack it"
done
log "binaries: $(for b in "${bins[@]}"; do basename "$b"; done | tr '\n' ' ')"

# A build still linking would put binaries of two builds in the image (seen: the DDS types no
# longer match and the world discovers no body): wait until build/bin is quiet for 5 s.
bin_sum() { sha256sum "${bins[@]}" 2>/dev/null | awk '{print $1}' | sha256sum | cut -c1-16; }
newest_age() { echo $(( $(date +%s) - $(stat -c %Y "${bins[@]}" | sort -n | tail -1) )); }
waited=0
while :; do
    s1=$(bin_sum)
    if [ "$(newest_age)" -ge 5 ]; then sleep 2; [ "$(bin_sum)" = "$s1" ] && break; fi
    [ "$waited" = 0 ] && log "build/bin changed in the last seconds (a build running?): waiting for it to settle"
    waited=$((waited + 3)); [ "$waited" -le 600 ] || die "build/bin kept changing for 10 minutes"
    sleep 3
done
BIN_SUM="$s1"

if [ "$rebuild_base" = 0 ] && [ "${SWARM_FORCE_BUILD:-0}" != 1 ] \
   && [ "$(docker image inspect -f '{{index .Config.Labels "org.swarm.bin-sum"}}' "$IMAGE" 2>/dev/null)" = "$BIN_SUM" ]; then
    log "$IMAGE is up to date (same binaries, sum $BIN_SUM); SWARM_FORCE_BUILD=1 rebuilds it"
    exit 0
fi

packages=""
if command -v dpkg >/dev/null 2>&1; then
    # one dpkg -S for every library under each of its names (usrmerge: /lib vs /usr/lib)
    paths=$(for b in "${bins[@]}"; do ldd "$b" 2>/dev/null | awk '$3 ~ /^\// {print $3}'; done | sort -u \
        | while read -r l; do echo "$l"; readlink -f "$l"
              case "$l" in /usr/*) echo "${l#/usr}" ;; *) echo "/usr$l" ;; esac; done | sort -u)
    # shellcheck disable=SC2086
    packages=$({ dpkg -S $paths 2>/dev/null || true; } | cut -d: -f1 | tr ', ' '\n\n' | grep -v '^$' | sort -u \
        | grep -v '^libc6$' | tr '\n' ' ')
fi
if [ -z "${packages// /}" ]; then
    packages=""   # the Dockerfile's default list is used
    log "could not derive packages with dpkg; using the Dockerfile's default list"
else
    log "runtime packages (ldd + dpkg -S): $packages"
fi

# --- 2. the Debian mirror this machine uses ------------------------------------------------
apt_uris() {  # every URI of Debian's archive configured for apt, one-line and deb822 formats
    cat /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null \
        | awk '$1=="deb" { for (i=2;i<=NF;i++) if ($i ~ /^[a-z]+:\/\//) { print $i; break } }'
    cat /etc/apt/sources.list.d/*.sources 2>/dev/null | awk 'tolower($1)=="uris:" { for (i=2;i<=NF;i++) print $i }'
}
MIRROR="${SWARM_DEBIAN_MIRROR:-$(apt_uris | grep -E '/debian/?$' | head -1)}"
MIRROR="${MIRROR:-http://deb.debian.org/debian}"
SECURITY_MIRROR="${SWARM_SECURITY_MIRROR:-$(apt_uris | grep -E '/debian-security/?$' | head -1)}"
SECURITY_MIRROR="${SECURITY_MIRROR:-${MIRROR%/debian}/debian-security}"
MIRROR="${MIRROR%/}"; SECURITY_MIRROR="${SECURITY_MIRROR%/}"
log "Debian mirror: $MIRROR (security: $SECURITY_MIRROR)"

# --- 3. the base image: debootstrap tarball (cached) -> docker import -----------------------
mkdir -p "$CACHE"
if [ "$rebuild_base" = 1 ]; then
    rm -f "$TARBALL"
    docker image rm -f "$BASE_IMAGE" >/dev/null 2>&1 || true
fi
if [ ! -s "$TARBALL" ]; then
    if ! command -v debootstrap >/dev/null 2>&1; then
        log "installing debootstrap (apt-get)"
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap >/dev/null \
            || { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq debootstrap >/dev/null; } \
            || skip "debootstrap is not installed and could not be installed"
    fi
    root="$CACHE/rootfs.tmp.$$"
    rm -rf "$root"; mkdir -p "$root"
    trap 'rm -rf "$root" "$TARBALL.tmp"' EXIT
    log "debootstrap --variant=minbase $SUITE from $MIRROR (first run only; takes a few minutes)"
    if ! timeout 1200 debootstrap --variant=minbase --arch=amd64 "$SUITE" "$root" "$MIRROR" \
            > "$CACHE/debootstrap.log" 2>&1; then
        tail -20 "$CACHE/debootstrap.log" >&2
        die "debootstrap failed (log: $CACHE/debootstrap.log)"
    fi
    rm -rf "$root"/var/cache/apt/archives/*.deb "$root"/var/lib/apt/lists/* "$root"/tmp/* 2>/dev/null || true
    tar --numeric-owner -C "$root" -cf "$TARBALL.tmp" .
    mv "$TARBALL.tmp" "$TARBALL"
    rm -rf "$root"; trap - EXIT
    log "cached root file system: $TARBALL ($(du -h "$TARBALL" | cut -f1))"
    docker image rm -f "$BASE_IMAGE" >/dev/null 2>&1 || true
else
    log "using cached root file system $TARBALL"
fi
if ! docker image inspect "$BASE_IMAGE" >/dev/null 2>&1; then
    log "docker import $TARBALL as $BASE_IMAGE"
    docker import "$TARBALL" "$BASE_IMAGE" >/dev/null
else
    log "base image $BASE_IMAGE already present"
fi

# --- 4. docker build ----------------------------------------------------------------------
ctx=$(mktemp -d /tmp/swarm-docker-ctx.XXXXXX)
trap 'rm -rf "$ctx"' EXIT
mkdir -p "$ctx/bin"
cp "$here/Dockerfile" "$ctx/Dockerfile"
cp -p "${bins[@]}" "$ctx/bin/"
build_args=(--build-arg "BASE_IMAGE=$BASE_IMAGE" --build-arg "MIRROR=$MIRROR"
            --build-arg "SECURITY_MIRROR=$SECURITY_MIRROR" --label "org.swarm.bin-sum=$BIN_SUM")
[ -n "$packages" ] && build_args+=(--build-arg "PACKAGES=$packages")
log "docker build --network host -t $IMAGE"
# The legacy builder honours --network host for RUN steps on every daemon version here.
if ! DOCKER_BUILDKIT=0 timeout 1800 docker build --network host "${build_args[@]}" -t "$IMAGE" "$ctx" \
        > "$CACHE/docker-build.log" 2>&1; then
    tail -30 "$CACHE/docker-build.log" >&2
    die "docker build failed (log: $CACHE/docker-build.log)"
fi
awk '/^Step /{ if (st) print "    " st (c ? "  (cached)" : ""); st=substr($0,1,90); c=0 }
     / Using cache/{ c=1 } END { if (st) print "    " st (c ? "  (cached)" : "") }' "$CACHE/docker-build.log"
log "built $IMAGE ($(docker image inspect -f '{{.Size}}' "$IMAGE" | awk '{printf "%.0f MB", $1/1e6}')) in $(( $(date +%s) - t0 )) s"

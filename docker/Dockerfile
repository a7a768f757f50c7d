# Runtime image of the swarm emulator: the project's binaries (build/bin/*) in /opt/swarm/bin
# on a Debian 12 base made locally with debootstrap (see docker/build-image.sh).
# Nothing here pulls from a container registry: BASE_IMAGE is the locally imported rootfs.
ARG BASE_IMAGE=swarm-emulator-base:bookworm
FROM ${BASE_IMAGE}

ARG MIRROR=http://deb.debian.org/debian
ARG SECURITY_MIRROR=http://deb.debian.org/debian-security
# Runtime libraries of the binaries (computed by build-image.sh from ldd + dpkg -S).
ARG PACKAGES="libfastrtps2.9 libfastcdr1 libfoonathan-memory0.7.2 libtinyxml2-9 libddsc0debian libiceoryx-binding-c2 libiceoryx-posh2 libiceoryx-hoofs2 libiceoryx-platform2 libprotobuf32 libyaml-cpp0.7 libbullet3.24 libsqlite3-0 libssl3 zlib1g libstdc++6 libgcc-s1 libacl1"
ARG EXTRA_PACKAGES="iproute2 procps"

ENV DEBIAN_FRONTEND=noninteractive LANG=C.UTF-8
RUN printf 'deb %s bookworm main\ndeb %s bookworm-updates main\ndeb %s bookworm-security main\n' \
        "$MIRROR" "$MIRROR" "$SECURITY_MIRROR" > /etc/apt/sources.list \
 && apt-get update \
 && apt-get install -y --no-install-recommends $PACKAGES $EXTRA_PACKAGES \
 && apt-get clean && rm -rf /var/lib/apt/lists/*

COPY bin/ /opt/swarm/bin/
RUN set -e; for b in /opt/swarm/bin/*; do \
        if ldd "$b" | grep -q 'not found'; then echo "missing libraries for $b:"; ldd "$b" | grep 'not found'; exit 1; fi; \
    done; ls -l /opt/swarm/bin
ENV PATH=/opt/swarm/bin:$PATH
WORKDIR /run/swarm
CMD ["swarm-world", "--help"]

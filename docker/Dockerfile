# escort in a container: Debian 12, Fast DDS 2.9 from Debian's packages; two stages.
#   docker build -f docker/Dockerfile -t escort .        (from the repository root)
#   docker compose -f docker/compose.yaml up             (see compose.yaml)
# The builder compiles and installs into /opt/escort; the runtime stage has only the shared
# libraries the programs load, and /opt/escort (bin/escort-*, share/escort). The apt layers come
# before any source is copied, and .dockerignore keeps build trees, docs, tests and mission output
# out of the context: editing those, or running a mission, rebuilds nothing.
# Where debian:12 cannot be pulled, tests/containers/test_containers.sh makes it with debootstrap.
ARG BASE=debian:12

FROM ${BASE} AS builder
ENV DEBIAN_FRONTEND=noninteractive
COPY scripts/debian-packages.txt /tmp/debian-packages.txt
# The project's package list, less what only the tests (-DBUILD_TESTING=OFF below) or the running
# programs need.
RUN apt-get update \
 && apt-get install -y --no-install-recommends $(grep -vE '^\s*(#|$)' /tmp/debian-packages.txt \
      | grep -vxE 'libgtest-dev|libgmock-dev|libbenchmark-dev|librapidcheck-dev|iproute2|git|gnuplot-nox') \
 && rm -rf /var/lib/apt/lists/*
COPY . /src
RUN cmake -S /src -B /build -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF \
 && cmake --build /build -j "$(nproc)" \
 && cmake --install /build --prefix /opt/escort --strip

FROM ${BASE}
ENV DEBIAN_FRONTEND=noninteractive
# More Debian packages for the image, e.g. --build-arg EXTRA_PACKAGES=gnuplot-nox for
# `escort-experiment plot` (it brings cairo, pango and glib; without it, plot says gnuplot is missing).
ARG EXTRA_PACKAGES=
# The runtime packages of the libraries the programs link (readelf -d NEEDED, dpkg -S):
# Fast DDS and Fast CDR, yaml-cpp, OpenCV core/imgproc/imgcodecs, fuzzylite (spdlog, Eigen, CLI11
# and nlohmann-json are header-only here). OpenCV's core links libGLX, whose package libglx0 depends
# on Mesa's GLX driver and through it on LLVM (libglx-mesa0 -> libgl1-mesa-dri -> libllvm15, libz3:
# 165 MB). No escort program opens a GL context, so an empty stand-in package named libglx-mesa0
# (built here with dpkg-deb, held) satisfies that dependency; libGLX.so.0 itself is installed.
# From these packages, no documentation, manual pages or translations (as Debian's slim images),
# and none of the data files of what imgcodecs links but escort never calls: GDAL and PROJ read
# theirs (/usr/share/gdal, /usr/share/proj: 25 MB) only for georeferenced rasters, which OpenCV
# hands to GDAL only when asked (IMREAD_LOAD_GDAL); X11's locale tables and fonts, only for a display.
RUN printf 'path-exclude=%s\n' '/usr/share/doc/*' '/usr/share/man/*' '/usr/share/info/*' \
      '/usr/share/locale/*' '/usr/share/gdal/*' '/usr/share/proj/*' '/usr/share/X11/*' \
      '/usr/share/fonts/*' > /etc/dpkg/dpkg.cfg.d/escort-slim \
 && echo 'path-include=/usr/share/doc/*/copyright' >> /etc/dpkg/dpkg.cfg.d/escort-slim \
 && mkdir -p /tmp/glx/DEBIAN \
 && printf '%s\n' 'Package: libglx-mesa0' 'Version: 0~escort1' "Architecture: $(dpkg --print-architecture)" \
      'Maintainer: escort <escort@localhost>' 'Provides: libglx-vendor' \
      'Description: empty stand-in for the Mesa GLX driver (no GL in escort images)' \
      > /tmp/glx/DEBIAN/control \
 && dpkg-deb -b /tmp/glx /tmp/glx.deb >/dev/null && dpkg -i /tmp/glx.deb && apt-mark hold libglx-mesa0 \
 && rm -rf /tmp/glx /tmp/glx.deb \
 && apt-get update \
 && apt-get install -y --no-install-recommends \
      libfastrtps2.9 libfastcdr1 libyaml-cpp0.7 \
      libopencv-core406 libopencv-imgproc406 libopencv-imgcodecs406 libfuzzylite6.0 $EXTRA_PACKAGES \
 && rm -rf /var/lib/apt/lists/* /var/cache/apt/*.bin /var/log/apt /var/log/dpkg.log
# Fast DDS's discovery server (for networks without multicast, see the README): a 100 KB program
# of fastdds-tools, whose package would add Python (40 MB) for its `fastdds` wrapper script.
COPY --from=builder /usr/bin/fast-discovery-server /usr/local/bin/fast-discovery-server
COPY --from=builder /opt/escort /opt/escort
# Fail the build, not a mission, when a library is missing: every program must start, and a short
# mission must find share/escort (fuzzy rule bases) and write its picture, a map be read (imgcodecs).
RUN if ldd /opt/escort/bin/* /usr/local/bin/* | grep 'not found'; then exit 1; fi \
 && for p in /opt/escort/bin/*; do "$p" --help >/dev/null || exit 1; done \
 && cd /tmp && /opt/escort/bin/escort-sim -q --scouts 3 --seed 1 --picture smoke.png >/dev/null \
 && /opt/escort/bin/escort-map generate --seed 3 --width 64 --height 256 -o map.png >/dev/null \
 && /opt/escort/bin/escort-map info map.png >/dev/null && rm smoke.png map.png
# Containers do not share /dev/shm: UDP only. The programs find share/escort next to their bin/.
ENV PATH=/opt/escort/bin:$PATH \
    ESCORT_TRANSPORT=udp
WORKDIR /tmp
CMD ["escort-sim", "--scouts", "3", "--seed", "1"]

# escort in a container: Debian 12 with Fast DDS 2.9 from Debian's packages.
#   docker build -f docker/Dockerfile -t escort .
#   docker compose -f docker/compose.yaml up
FROM debian:12
ENV DEBIAN_FRONTEND=noninteractive
COPY scripts/debian-packages.txt /tmp/debian-packages.txt
RUN apt-get update \
 && apt-get install -y --no-install-recommends $(grep -vE '^\s*(#|$)' /tmp/debian-packages.txt) \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /opt/escort
COPY . /opt/escort/src
RUN cmake -S src -B build -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF \
 && cmake --build build -j "$(nproc)" \
 && cp build/bin/escort-* /usr/local/bin/ \
 && mkdir -p /etc/escort && cp -r src/config/* /etc/escort/
# Containers do not share /dev/shm: UDP only, with the profile file and rule bases installed above.
ENV ESCORT_TRANSPORT=udp \
    ESCORT_QOS_FILE=/etc/escort/escort_qos.xml \
    ESCORT_FUZZY_DIR=/etc/escort/fuzzy \
    ESCORT_DOMAIN=0
CMD ["escort-world", "--help"]

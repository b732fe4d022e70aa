# A distributed escort mission: one container per process (world, convoy, three scouts) on one bridge
# network, UDP only (multicast discovery). Run from the repository root; Compose v2 spells it
# `docker compose`, Debian 12's docker-compose package (v1.29) `docker-compose`, same arguments:
#
#   docker compose -f docker/compose.yaml up --build           # lockstep mission, seed 1
#   docker-compose -f docker/compose.yaml up --build           # the same with Compose v1
#   docker compose -f docker/compose.yaml down                 # remove the containers and network
#
# Its report, docker/out/report.json, is byte for byte `escort-sim --scouts 3 --seed 1 --report X`
# (tests/containers/test_containers.sh checks it); the picture is docker/out/mission.png.
#
# A watchable mission: the world free-running at ESCORT_RATE ticks a second (default 10: about
# 110 s), long enough to kill a scout by hand and watch the team re-spread:
#
#   docker compose -f docker/compose.yaml --profile live up world-live     # or docker-compose ...
#   docker compose -f docker/compose.yaml kill -s KILL scout2    # the world: "escort-scout-2 lost"
#   docker compose -f docker/compose.yaml start scout2           # it rejoins (transient-local state)
#   docker compose -f docker/compose.yaml run --rm spy           # escort/status as JSON lines
#
# Its report is docker/out/live.json. The containers run as ESCORT_USER (default 1000:1000), not
# as root, so that what they write into docker/out belongs to you: docker/out comes with the
# repository (its .gitignore keeps the output out of git), and a user other than 1000 says
#   ESCORT_USER="$(id -u):$(id -g)" docker compose -f docker/compose.yaml up
# Other variables: ESCORT_IMAGE (image name, default escort), ESCORT_OUT (the output directory,
# default docker/out), ESCORT_DOMAIN (default 7). tests/multihost/test_netns.sh runs the same
# topology in network namespaces, without a Docker engine.
x-escort: &escort
  image: ${ESCORT_IMAGE:-escort}
  build:
    context: ..
    dockerfile: docker/Dockerfile
  networks: [escort]
  user: "${ESCORT_USER:-1000:1000}"
  environment:
    ESCORT_DOMAIN: "${ESCORT_DOMAIN:-7}"
    ESCORT_TRANSPORT: udp

services:
  world:
    <<: *escort
    command: ["escort-world", "--seed", "1", "--scouts", "3", "--wait", "120",
              "--report", "/out/report.json", "--picture", "/out/mission.png"]
    volumes: ["${ESCORT_OUT:-./out}:/out"]
  world-live:
    <<: *escort
    profiles: [live]
    depends_on: [convoy, scout1, scout2, scout3]
    command: ["escort-world", "--seed", "1", "--scouts", "3", "--rate", "${ESCORT_RATE:-10}", "--wait", "120",
              "--report", "/out/live.json", "--picture", "/out/live.png"]
    volumes: ["${ESCORT_OUT:-./out}:/out"]
  convoy:
    <<: *escort
    command: ["escort-convoy", "--wait", "120"]
  scout1:
    <<: *escort
    command: ["escort-scout", "--id", "1", "--wait", "120"]
  scout2:
    <<: *escort
    command: ["escort-scout", "--id", "2", "--wait", "120"]
  scout3:
    <<: *escort
    command: ["escort-scout", "--id", "3", "--wait", "120"]
  spy:
    <<: *escort
    profiles: [tools]
    command: ["escort-spy", "echo", "status", "--json"]

networks:
  escort:
    driver: bridge

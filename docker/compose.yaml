# A distributed escort mission: one container per process, on one bridge network (UDP multicast
# discovery). Start:  docker compose -f docker/compose.yaml up --build
# Kill a scout and watch the team re-spread:  docker compose -f docker/compose.yaml kill -s KILL scout2
# Watch the topics from another container:    docker compose -f docker/compose.yaml run --rm spy
# tests/multihost/test_netns.sh runs the same topology in network namespaces.
x-escort: &escort
  image: escort
  build:
    context: ..
    dockerfile: docker/Dockerfile
  networks: [escort]
  environment:
    ESCORT_DOMAIN: "7"
    ESCORT_TRANSPORT: udp

services:
  world:
    <<: *escort
    command: ["escort-world", "--scouts", "3", "--wait", "120", "--report", "/out/report.json", "--picture", "/out/mission.png"]
    volumes: ["./out:/out"]
  convoy:
    <<: *escort
    command: ["escort-convoy", "--wait", "120"]
  scout1:
    <<: *escort
    command: ["escort-scout", "--id", "1", "--set", "mission.scouts=3", "--wait", "120"]
  scout2:
    <<: *escort
    command: ["escort-scout", "--id", "2", "--set", "mission.scouts=3", "--wait", "120"]
  scout3:
    <<: *escort
    command: ["escort-scout", "--id", "3", "--set", "mission.scouts=3", "--wait", "120"]
  spy:
    <<: *escort
    profiles: [tools]
    command: ["escort-spy", "echo", "status"]

networks:
  escort:
    driver: bridge

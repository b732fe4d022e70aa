# DDS Security for docker/compose.yaml (issue 17): every container joins as its own identity of a
# key directory made by scripts/escort-pki, and sees only the mission's public files and its own
# identity (never the CA keys in KEYS/ca, nor another container's key). On top of compose.yaml:
#
#   scripts/escort-pki init docker/keys --scouts 3       # as the user the containers run as (ESCORT_USER)
#   docker compose -f docker/compose.yaml -f docker/compose.secure.yaml up --build
#   docker compose -f docker/compose.yaml -f docker/compose.secure.yaml --profile live up world-live
#
# The report is the same as without security (docker/out/report.json). ESCORT_KEYS names another
# key directory (default docker/keys). The keys are 0600: the containers' user (ESCORT_USER, default
# 1000:1000) must own them, or the processes exit 2 naming the unreadable key.
x-public:
  - &identity_ca "${ESCORT_KEYS:-./keys}/identity_ca.pem:/keys/identity_ca.pem:ro"
  - &permissions_ca "${ESCORT_KEYS:-./keys}/permissions_ca.pem:/keys/permissions_ca.pem:ro"
  - &governance "${ESCORT_KEYS:-./keys}/governance.p7s:/keys/governance.p7s:ro"
x-secure-env: &secure_env
  ESCORT_SECURITY: /keys

services:
  world:
    environment: *secure_env
    volumes: [*identity_ca, *permissions_ca, *governance, "${ESCORT_KEYS:-./keys}/world:/keys/world:ro"]
  world-live:
    environment: *secure_env
    volumes: [*identity_ca, *permissions_ca, *governance, "${ESCORT_KEYS:-./keys}/world:/keys/world:ro"]
  convoy:
    environment: *secure_env
    volumes: [*identity_ca, *permissions_ca, *governance, "${ESCORT_KEYS:-./keys}/convoy:/keys/convoy:ro"]
  scout1:
    environment: *secure_env
    volumes: [*identity_ca, *permissions_ca, *governance, "${ESCORT_KEYS:-./keys}/scout-1:/keys/scout-1:ro"]
  scout2:
    environment: *secure_env
    volumes: [*identity_ca, *permissions_ca, *governance, "${ESCORT_KEYS:-./keys}/scout-2:/keys/scout-2:ro"]
  scout3:
    environment: *secure_env
    volumes: [*identity_ca, *permissions_ca, *governance, "${ESCORT_KEYS:-./keys}/scout-3:/keys/scout-3:ro"]
  spy:
    environment: *secure_env
    volumes: [*identity_ca, *permissions_ca, *governance, "${ESCORT_KEYS:-./keys}/monitor:/keys/monitor:ro"]

# docker/compose.yaml - three cfacsd sharing one job store behind nginx, on
# the host network (this kind of machine runs dockerd with --bridge=none).
# docker-compose (v1, Debian's docker-compose package) from the checkout:
#   docker-compose -f docker/compose.yaml -p cfacs up -d --build
# The daemons share the SQLite store file on the volume "data" (one host:
# the store's locking works between the containers of one kernel); nginx
# listens on 127.0.0.1:18080. PostgreSQL is not part of it: the
# PostgreSQL store backend is not built yet.
version: "3.4"
x-daemon: &daemon
  image: cfacs:local
  build:
    context: ..
    dockerfile: docker/Dockerfile
    target: runtime
    network: host
  network_mode: host
  volumes:
    - data:/data
  restart: on-failure
services:
  cfacsd1:
    <<: *daemon
    environment:
      CFACSD_LISTEN: 127.0.0.1:18081
  cfacsd2:
    <<: *daemon
    environment:
      CFACSD_LISTEN: 127.0.0.1:18082
  cfacsd3:
    <<: *daemon
    environment:
      CFACSD_LISTEN: 127.0.0.1:18083
  lb:
    image: cfacs-lb:local
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: lb
      network: host
    network_mode: host
    depends_on:
      - cfacsd1
      - cfacsd2
      - cfacsd3
volumes:
  data:

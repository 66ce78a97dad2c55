# docker/Dockerfile - images of cfacsd and of its load balancer, built FROM
# a Debian bookworm base imported locally (no registry is needed; see
# scripts/docker-test.sh, which makes debian-local:bookworm with
# debootstrap). Build with the host network so apt reaches Debian:
#   docker build --network=host -f docker/Dockerfile -t cfacs:local .
#   docker build --network=host -f docker/Dockerfile --target lb -t cfacs-lb:local .
# Stages:
#   build    the -dev packages and the Makefile's build/cfacsd (the
#            daemon alone: no test tooling is installed or run here)
#   runtime  (default) the libraries and the binary, user cfacs (not
#            root), the store under the volume /data, a healthcheck on
#            GET /livez at the port of CFACSD_LISTEN
#   lb       nginx with docker/nginx.conf, for docker/compose.yaml
ARG BASE=debian-local:bookworm

FROM ${BASE} AS build
RUN apt-get update -q \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
      gcc libc6-dev make pkg-config liblapack-dev libblas-dev libcjson-dev \
      libmicrohttpd-dev libsqlite3-dev zlib1g-dev libgnutls28-dev \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY . /src
RUN make -j"$(nproc)" build/cfacsd

FROM ${BASE} AS runtime
RUN apt-get update -q \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends \
      liblapack3 libblas3 libcjson1 libmicrohttpd12 libsqlite3-0 zlib1g \
      libgnutls30 \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --home-dir /data --shell /usr/sbin/nologin cfacs \
 && mkdir -p /data \
 && chown cfacs:cfacs /data
COPY --from=build /src/build/cfacsd /usr/local/bin/cfacsd
USER cfacs
VOLUME /data
ENV CFACSD_LISTEN=127.0.0.1:8080 CFACSD_DB=/data/cfacs.db
# bash's /dev/tcp: no HTTP client in the image
HEALTHCHECK --interval=5s --timeout=3s --start-period=5s --retries=3 \
  CMD ["bash", "-c", "exec 3<>/dev/tcp/127.0.0.1/${CFACSD_LISTEN##*:} && printf 'GET /livez HTTP/1.0\\r\\nHost: 127.0.0.1\\r\\n\\r\\n' >&3 && head -n 1 <&3 | grep -q ' 200 '"]
ENTRYPOINT ["/usr/local/bin/cfacsd"]

FROM ${BASE} AS lb
RUN apt-get update -q \
 && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends nginx \
 && rm -rf /var/lib/apt/lists/*
COPY docker/nginx.conf /etc/nginx/nginx.conf
ENTRYPOINT ["nginx", "-g", "daemon off;"]

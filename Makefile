# cfacs - build, test and benchmark.
#
# Layers build as static libraries so the linker enforces the dependency
# direction: core (numerics, libc + LAPACK only) <- api (JSON, files) <- cli
# and server. Every target that compiles first runs scripts/deps.sh for the
# packages it needs (run: compiler and libraries; test: also libcurl,
# Node.js and Chromium; dev: clang-format), which installs the missing ones
# and is a no-op otherwise. The targets that build do so in parallel, one
# job per core, unless the command line says -j.

BUILD      ?= build
CC         ?= cc
CXX        ?= g++
PKG_CONFIG ?= pkg-config
NPROC      := $(shell nproc 2>/dev/null || echo 2)
# -j for the inner make of a target that builds: one job per core, unless
# make was given -j itself (its jobserver is then shared)
PARALLEL = $(if $(filter -j% --jobserver%,$(MAKEFLAGS)),,-j$(NPROC))

# Warnings. Left out on purpose: -Wconversion and -Wdouble-promotion (index
# and size arithmetic between int and size_t is checked by hand at the API
# boundary; the warnings would bury real ones under casts).
WARN := -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes \
        -Wmissing-prototypes -Wold-style-definition -Wwrite-strings \
        -Wformat=2 -Wundef -Wvla -Wcast-qual -Werror
OPT      ?= -O2 -g
SANITIZE ?=
CFLAGS_ALL := -std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE $(WARN) $(OPT) $(SANITIZE) \
              -MMD -MP -I. $(CFLAGS)
CXXFLAGS_ALL := -std=c++17 -Wall -Wextra -Werror $(OPT) $(SANITIZE) -MMD -MP \
                -I. $(CXXFLAGS)
LDFLAGS_ALL := $(SANITIZE) $(LDFLAGS)

# LAPACK, and BLAS itself: core/linalg.c calls dtbsv directly
LAPACK_LIBS = $(shell $(PKG_CONFIG) --libs lapack blas 2>/dev/null || echo -llapack -lblas)
CJSON_CFLAGS = $(shell $(PKG_CONFIG) --cflags libcjson 2>/dev/null)
CJSON_LIBS = $(shell $(PKG_CONFIG) --libs libcjson 2>/dev/null || echo -lcjson)
DC_LIBS =
MHD_CFLAGS = $(shell $(PKG_CONFIG) --cflags libmicrohttpd 2>/dev/null)
MHD_LIBS = $(shell $(PKG_CONFIG) --libs libmicrohttpd 2>/dev/null || echo -lmicrohttpd)
SQLITE_LIBS = $(shell $(PKG_CONFIG) --libs sqlite3 2>/dev/null || echo -lsqlite3)
# zlib: result documents are stored deflated (server/store_z.c)
ZLIB_LIBS = $(shell $(PKG_CONFIG) --libs zlib 2>/dev/null || echo -lz)
CURL_LIBS = $(shell $(PKG_CONFIG) --libs libcurl 2>/dev/null || echo -lcurl)
# GnuTLS: SHA-256 of bearer tokens and the TLS credentials (server/ only)
GNUTLS_CFLAGS = $(shell $(PKG_CONFIG) --cflags gnutls 2>/dev/null)
GNUTLS_LIBS = $(shell $(PKG_CONFIG) --libs gnutls 2>/dev/null || echo -lgnutls)

CORE_SRC := $(wildcard core/*.c)
CORE_OBJ := $(CORE_SRC:%.c=$(BUILD)/%.o)
API_SRC  := $(wildcard api/*.c)
API_CXX  := $(wildcard api/*.cc)
API_OBJ  := $(API_SRC:%.c=$(BUILD)/%.o) $(API_CXX:%.cc=$(BUILD)/%.o)

# server/: every file but main.c goes into libcfserver.a (tests link it).
SERVER_SRC := $(filter-out server/main.c,$(wildcard server/*.c))
SERVER_OBJ := $(SERVER_SRC:%.c=$(BUILD)/%.o) $(BUILD)/gen/openapi_spec.o \
              $(BUILD)/gen/web_assets.o
# The dashboard's built files (web/README.md: committed, so that the
# daemon builds without npm), embedded into the daemon.
WEB_DIST := $(sort $(wildcard web/dist/*))

CORE_LIB := $(BUILD)/libcfcore.a
API_LIB  := $(BUILD)/libcfapi.a
SERVER_LIB := $(BUILD)/libcfserver.a

CORE_LINK := $(CORE_LIB) $(LAPACK_LIBS) -lm
API_LINK  := $(API_LIB) $(CORE_LINK) $(CJSON_LIBS) $(DC_LIBS)
SERVER_LINK := $(SERVER_LIB) $(API_LINK) $(MHD_LIBS) $(SQLITE_LIBS) $(ZLIB_LIBS) \
               $(GNUTLS_LIBS) -lpthread

TEST_CORE_SRC := $(wildcard tests/core/test_*.c)
TEST_API_SRC  := $(wildcard tests/api/test_*.c)
TEST_CLI_SRC  := $(wildcard tests/cli/test_*.c)
TEST_CORE_BIN := $(TEST_CORE_SRC:%.c=$(BUILD)/%)
TEST_API_BIN  := $(TEST_API_SRC:%.c=$(BUILD)/%)
TEST_CLI_BIN  := $(TEST_CLI_SRC:%.c=$(BUILD)/%)
TEST_SERVER_SRC := $(wildcard tests/server/test_*.c)
TEST_HTTP_SRC   := $(wildcard tests/http/test_*.c)
TEST_SERVER_BIN := $(TEST_SERVER_SRC:%.c=$(BUILD)/%)
TEST_HTTP_BIN   := $(TEST_HTTP_SRC:%.c=$(BUILD)/%)
# shared helpers of the HTTP tests (tests/http/*.c other than test_*.c)
HTTP_HELPER_SRC := $(filter-out tests/http/test_%.c,$(wildcard tests/http/*.c))
HTTP_HELPER_OBJ := $(HTTP_HELPER_SRC:%.c=$(BUILD)/%.o)
TEST_BIN      := $(TEST_CORE_BIN) $(TEST_API_BIN) $(TEST_CLI_BIN) \
                 $(TEST_SERVER_BIN) $(TEST_HTTP_BIN)

CLI_BIN   := $(BUILD)/cfacs-check $(BUILD)/cfacs $(BUILD)/cfacsd
BENCH_BIN := $(BUILD)/bench-core $(BUILD)/bench-numfmt $(BUILD)/bench-jsonw \
             $(BUILD)/bench-document $(BUILD)/bench-inproc $(BUILD)/bench-sweep \
             $(BUILD)/bench-presets

.PHONY: all deps deps-run deps-test deps-dev test bench asan clean check-layers check-xreq check-banned \
        format check-format run web
.DEFAULT_GOAL := all

all: deps-test
	@$(MAKE) --no-print-directory $(PARALLEL) build-all

.PHONY: build-all
build-all: $(CORE_LIB) $(API_LIB) $(SERVER_LIB) $(CLI_BIN) $(TEST_BIN) $(BENCH_BIN)

deps:
	@bash scripts/deps.sh all

deps-run:
	@bash scripts/deps.sh run

deps-test:
	@bash scripts/deps.sh test

deps-dev:
	@bash scripts/deps.sh dev

$(BUILD)/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS_ALL) $(CJSON_CFLAGS) $(MHD_CFLAGS) $(GNUTLS_CFLAGS) -c $< -o $@

$(BUILD)/%.o: %.cc
	@mkdir -p $(dir $@)
	$(CXX) $(CXXFLAGS_ALL) -c $< -o $@

$(CORE_LIB): $(CORE_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@ && ar rcs $@ $^

$(API_LIB): $(API_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@ && ar rcs $@ $^

$(BUILD)/gen/openapi_spec.c: openapi.yaml scripts/embed.sh
	@mkdir -p $(dir $@)
	bash scripts/embed.sh openapi.yaml server_openapi_yaml $@

$(BUILD)/gen/openapi_spec.o: $(BUILD)/gen/openapi_spec.c
	$(CC) -std=c11 $(OPT) $(SANITIZE) -c $< -o $@

$(BUILD)/gen/web_assets.c: web/dist $(WEB_DIST) scripts/embed-web.sh
	@mkdir -p $(dir $@)
	bash scripts/embed-web.sh web/dist $@

$(BUILD)/gen/web_assets.o: $(BUILD)/gen/web_assets.c server/static_files.h
	$(CC) -std=c11 $(OPT) $(SANITIZE) -I. -c $< -o $@

$(SERVER_LIB): $(SERVER_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@ && ar rcs $@ $^

$(BUILD)/cfacsd: $(BUILD)/server/main.o $(SERVER_LIB) $(API_LIB) $(CORE_LIB)
	$(CC) $(LDFLAGS_ALL) $< $(SERVER_LINK) -o $@

$(TEST_SERVER_BIN): $(BUILD)/tests/server/%: $(BUILD)/tests/server/%.o $(SERVER_LIB) $(API_LIB) $(CORE_LIB)
	$(CC) $(LDFLAGS_ALL) $< $(SERVER_LINK) -o $@

# HTTP tests drive a real build/cfacsd over loopback with libcurl; they link
# api/ only to read and check documents, never the server library.
$(TEST_HTTP_BIN): $(BUILD)/tests/http/%: $(BUILD)/tests/http/%.o $(HTTP_HELPER_OBJ) $(API_LIB) $(CORE_LIB)
	$(CC) $(LDFLAGS_ALL) $< $(HTTP_HELPER_OBJ) $(API_LINK) $(CURL_LIBS) -lpthread -o $@

# Core tests read real airfoil files through api/ (the core itself never
# does I/O), so they link both libraries.
$(TEST_CORE_BIN): $(BUILD)/tests/core/%: $(BUILD)/tests/core/%.o $(API_LIB) $(CORE_LIB)
	$(CC) $(LDFLAGS_ALL) $< $(API_LINK) -o $@

$(TEST_API_BIN): $(BUILD)/tests/api/%: $(BUILD)/tests/api/%.o $(API_LIB) $(CORE_LIB)
	$(CC) $(LDFLAGS_ALL) $< $(API_LINK) -o $@

$(TEST_CLI_BIN): $(BUILD)/tests/cli/%: $(BUILD)/tests/cli/%.o $(API_LIB) $(CORE_LIB)
	$(CC) $(LDFLAGS_ALL) $< $(API_LINK) -o $@

$(BUILD)/cfacs-check: $(BUILD)/cli/cfacs_check.o $(BUILD)/cli/check_cmd.o $(API_LIB) $(CORE_LIB)
	$(CC) $(LDFLAGS_ALL) $(BUILD)/cli/cfacs_check.o $(BUILD)/cli/check_cmd.o $(API_LINK) -o $@

CFACS_OBJ := $(BUILD)/cli/cfacs.o $(BUILD)/cli/check_cmd.o $(BUILD)/cli/cli_io.o \
             $(BUILD)/cli/compare_cmd.o
$(BUILD)/cfacs: $(CFACS_OBJ) $(API_LIB) $(CORE_LIB)
	$(CC) $(LDFLAGS_ALL) $(CFACS_OBJ) $(API_LINK) -o $@

$(BUILD)/bench-core: $(BUILD)/bench/bench_core.o $(API_LIB) $(CORE_LIB)
	$(CC) $(LDFLAGS_ALL) $< $(API_LINK) -o $@

$(BUILD)/bench-numfmt: $(BUILD)/bench/bench_numfmt.o $(API_LIB) $(CORE_LIB)
	$(CC) $(LDFLAGS_ALL) $< $(API_LINK) -o $@

$(BUILD)/bench-jsonw: $(BUILD)/bench/bench_jsonw.o $(API_LIB) $(CORE_LIB)
	$(CC) $(LDFLAGS_ALL) $< $(API_LINK) -o $@

$(BUILD)/bench-document: $(BUILD)/bench/bench_document.o $(API_LIB) $(CORE_LIB)
	$(CC) $(LDFLAGS_ALL) $< $(API_LINK) -o $@

$(BUILD)/bench-inproc: $(BUILD)/bench/bench_inproc.o $(API_LIB) $(CORE_LIB)
	$(CC) $(LDFLAGS_ALL) $< $(API_LINK) -lpthread -o $@

$(BUILD)/bench-sweep: $(BUILD)/bench/bench_sweep.o $(API_LIB) $(CORE_LIB)
	$(CC) $(LDFLAGS_ALL) $< $(API_LINK) -o $@

$(BUILD)/bench-presets: $(BUILD)/bench/bench_presets.o $(API_LIB) $(CORE_LIB)
	$(CC) $(LDFLAGS_ALL) $< $(API_LINK) -o $@

# The daemon with its embedded defaults: 127.0.0.1:8080, one worker per
# core, the SQLite job store in data/ (created on first start). Flags go in
# ARGS, e.g. make run ARGS="--listen 127.0.0.1:9000 --workers 4". Installs
# and builds only what the daemon needs. cfacsd refuses to run as root
# unless told --allow-root; make run is a developer's command on their own
# checkout, so as root (a container, a CI machine) it passes the flag and
# says so.
RUN_ROOT_FLAG = $(if $(filter 0,$(shell id -u)),--allow-root)
run: deps-run
	@$(MAKE) --no-print-directory $(PARALLEL) $(BUILD)/cfacsd
	@$(if $(RUN_ROOT_FLAG),echo "make run: running as root: passing --allow-root to cfacsd" >&2)
	./$(BUILD)/cfacsd --db data/cfacs.db $(RUN_ROOT_FLAG) $(ARGS)

# The test suite: every unit/property test program, then the reference
# check on the shipped cases, the OpenAPI check and the dashboard's checks
# (scripts/test-web.sh). Ends with the summed "N passed, N failed".
test: all check-layers
	@bash scripts/run-tests.sh $(BUILD)

bench: all
	@$(BUILD)/bench-core tests/data/airfoils/sc20714.dat
	@$(BUILD)/bench-numfmt
	@$(BUILD)/bench-jsonw
	@$(BUILD)/bench-document tests/data/airfoils/sc20714.dat
	@$(BUILD)/bench-presets tests/data/airfoils/sc20714.dat

# The solver over every shipped airfoil file (x surfaces, epsilons and
# segments): outcomes, QP solves and factorizations per case, and totals.
# SWEEP_BASE=FILE compares with an earlier run's output.
.PHONY: sweep
sweep: all
	@$(BUILD)/bench-sweep $(if $(SWEEP_BASE),--compare $(SWEEP_BASE)) tests/data/airfoils

# HTTP overhead: wrk against a real cfacsd (2 workers) on /v1/smooth, next
# to the same request's work in-process (build/bench-inproc); see
# scripts/bench-http.sh. Installs wrk with apt-get when it is missing.
.PHONY: bench-http
bench-http: all
	@bash scripts/bench-http.sh $(BUILD)

# The job path against synchronous requests (scripts/bench-jobs.sh): the
# 1000-variant sc20714 study as one job and as 1000 POST /v1/smooth from 2
# client threads, on a plain disk and with 5 ms added to every
# fsync/fdatasync of the daemon (build/libfsync-delay.so, LD_PRELOAD).
.PHONY: bench-jobs
bench-jobs: all $(BUILD)/bench-jobs $(BUILD)/libfsync-delay.so
	@bash scripts/bench-jobs.sh $(BUILD)

$(BUILD)/bench-jobs: $(BUILD)/bench/bench_jobs.o
	$(CC) $(LDFLAGS_ALL) $< $(CURL_LIBS) -lpthread -o $@

$(BUILD)/libfsync-delay.so: bench/fsync_delay.c
	@mkdir -p $(dir $@)
	$(CC) -O2 -Wall -Wextra -Werror -fPIC -shared $< -ldl -o $@

# Three daemons on one job store behind nginx, as plain processes, with a
# kill -9, a SIGSTOP past the lease and 1000 jobs (tests/cluster/).
.PHONY: cluster-test
cluster-test: deps-cluster
	@$(MAKE) --no-print-directory $(PARALLEL) $(BUILD)/cfacsd
	@python3 tests/cluster/cluster.py $(BUILD)

# The images of docker/Dockerfile and the stack of docker/compose.yaml,
# built and run for real with a study through nginx, then torn down
# (scripts/docker-test.sh; root, Debian's docker.io and docker-compose).
.PHONY: docker-test
docker-test: deps-docker
	@bash scripts/docker-test.sh $(BUILD)

.PHONY: deps-docker
deps-docker:
	@bash scripts/deps.sh docker

.PHONY: deps-cluster
deps-cluster:
	@bash scripts/deps.sh cluster

# AddressSanitizer + UndefinedBehaviorSanitizer build of everything, in its
# own folder, running the same test suite.
asan: deps-test
	@$(MAKE) --no-print-directory $(PARALLEL) BUILD=build-asan OPT="-O1 -g -fno-omit-frame-pointer" \
	    SANITIZE="-fsanitize=address,undefined -fno-sanitize-recover=all" build-all
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	    bash scripts/run-tests.sh build-asan

# ThreadSanitizer build of the server library, cfacsd and the server and
# HTTP tests, in build-tsan/; runs them and then test_http_mixed's mixed
# load (sync, jobs, cancellation, clients that hang up) for
# TSAN_SECONDS; any report fails (scripts/run-tsan.sh). Suppressions:
# scripts/tsan.supp (each one says why).
TSAN_SECONDS ?= 60
.PHONY: tsan build-tsan
tsan: deps-test
	@$(MAKE) --no-print-directory $(PARALLEL) BUILD=build-tsan OPT="-O1 -g -fno-omit-frame-pointer" \
	    SANITIZE="-fsanitize=thread" build-tsan
	@bash scripts/run-tsan.sh build-tsan $(TSAN_SECONDS)

build-tsan: $(BUILD)/cfacsd $(TEST_SERVER_BIN) $(TEST_HTTP_BIN)

# libFuzzer harnesses (fuzz/): clang with -fsanitize=fuzzer,address,
# undefined over api/ and core/ built the same way in build-fuzz/. make
# fuzz runs each for FUZZ_SECONDS (120), make fuzz-smoke for 20 (CI);
# both fail on any crash, leak, sanitizer report or input slower than
# 1 s (scripts/run-fuzz.sh). Seeds: fuzz/seeds/ and tests/data/airfoils;
# dictionaries: fuzz/dict/.
FUZZ_SECONDS ?= 120
FUZZ_CC ?= clang
FUZZ_SAN := -fsanitize=address,undefined -fno-sanitize-recover=all
FUZZ_HARNESS := $(patsubst fuzz/%.c,build-fuzz/%,$(wildcard fuzz/fuzz_*.c))
.PHONY: fuzz fuzz-smoke fuzz-build
fuzz-build: deps-dev deps-run
	@$(MAKE) --no-print-directory $(PARALLEL) BUILD=build-fuzz CC=$(FUZZ_CC) \
	    WARN="-Wall -Wextra" OPT="-O1 -g -fno-omit-frame-pointer" \
	    SANITIZE="$(FUZZ_SAN) -fsanitize=fuzzer-no-link" fuzz-harnesses

.PHONY: fuzz-harnesses
fuzz-harnesses: $(FUZZ_HARNESS)

$(FUZZ_HARNESS): build-fuzz/%: fuzz/%.c $(API_LIB) $(CORE_LIB)
	$(CC) $(CFLAGS_ALL) $(CJSON_CFLAGS) -fsanitize=fuzzer $< $(API_LINK) \
	    -fsanitize=fuzzer $(FUZZ_SAN) -o $@

fuzz: fuzz-build
	@bash scripts/run-fuzz.sh build-fuzz $(FUZZ_SECONDS)

fuzz-smoke: fuzz-build
	@bash scripts/run-fuzz.sh build-fuzz 20

check-layers:
	@bash scripts/check-layers.sh

# every x-req id of openapi.yaml is cited by at least one test
check-xreq:
	@bash scripts/check-xreq.sh

# banned calls (strcat, sprintf, atoi, ...) in every C file
check-banned:
	@bash scripts/check-banned.sh

# The dashboard's bundle (web/README.md): npm ci, then esbuild from web/src
# into web/dist, which is committed (make test checks that it equals a
# fresh build). Needed only after editing web/src.
.PHONY: web
web: deps-test
	cd web && npm ci --no-audit --no-fund --loglevel=error && node build.mjs

format: deps-dev
	clang-format -i $(CORE_SRC) $(wildcard core/*.h) $(API_SRC) $(wildcard api/*.h)

check-format: deps-dev
	clang-format --dry-run --Werror $(CORE_SRC) $(wildcard core/*.h) $(API_SRC) $(wildcard api/*.h)

clean:
	rm -rf build build-asan build-tsan build-fuzz

# The property-based stress test of issue 11 (tests/stress/): generator,
# independent checker and driver in STRESS_OBJ; build/cfacs-stress runs a
# large population by hand (make stress STRESS_ARGS="--count 100"), and the
# programs tests/stress/test_*.c (a small run, the shipped files, the
# reproducers of tests/data/stress/) run in make test.
STRESS_SRC := $(filter-out tests/stress/test_%.c tests/stress/cfacs_stress.c,\
                $(wildcard tests/stress/*.c))
STRESS_OBJ := $(STRESS_SRC:%.c=$(BUILD)/%.o)
TEST_STRESS_BIN := $(patsubst %.c,$(BUILD)/%,$(wildcard tests/stress/test_*.c))
STRESS_ARGS ?= --count 440 --recipes 4

build-all: $(BUILD)/cfacs-stress $(TEST_STRESS_BIN)

$(BUILD)/cfacs-stress: $(BUILD)/tests/stress/cfacs_stress.o $(STRESS_OBJ) $(API_LIB) $(CORE_LIB)
	$(CC) $(LDFLAGS_ALL) $< $(STRESS_OBJ) $(API_LINK) -o $@

$(TEST_STRESS_BIN): $(BUILD)/tests/stress/%: $(BUILD)/tests/stress/%.o $(STRESS_OBJ) $(API_LIB) $(CORE_LIB)
	$(CC) $(LDFLAGS_ALL) $< $(STRESS_OBJ) $(API_LINK) -o $@

.PHONY: stress
stress: all
	@$(BUILD)/cfacs-stress $(STRESS_ARGS)

# (build/docker-test holds dockerd's state: images with folders such as
# rc2.d, which are not dependency files)
-include $(shell find $(BUILD) -path $(BUILD)/docker-test -prune -o -name '*.d' -type f -print 2>/dev/null)

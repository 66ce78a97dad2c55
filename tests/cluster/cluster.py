#!/usr/bin/env python3
"""tests/cluster/cluster.py [BUILD] - several cfacsd behind nginx, as plain
processes, sharing one job store, disturbed while they work.

Starts 3 daemons (build/cfacsd, 2 workers each, 2 s leases, at most 5
attempts) on one SQLite store file in a fresh folder under /tmp, and nginx
(Debian's, from PATH or /usr/sbin) in front of them: least connections, a
failed or 503 answer to an idempotent request tried on the next daemon
(nginx never retries a POST unless told to), the daemons' 16 MiB body
limit.
Through nginx it submits JOBS jobs (single recipes and 5-variant studies of
tests/data/airfoils/sc20714.dat), and while they run: kill -9 of daemon 1
once a fifth of the variants are done, SIGSTOP of daemon 2 for twice the
lease, then SIGCONT. Then it waits for every job to end and checks:

  - every job ended succeeded with done == total (the recipes are valid);
  - every variant has its result in the store, and none was written twice
    (no job and variant with "written=yes" in two log lines of any daemon);
  - the stopped daemon's late results were refused ("written=no" in its
    log after SIGCONT) when another daemon finished a variant it held at
    the stop;
  - no variant was claimed more than the attempt limit (the store file);
  - the work was spread: both daemons that lived wrote results (the split,
    with the killed one's, is printed);
  - no sanitizer report in the daemons' logs (BUILD=build-asan).

PostgreSQL is not used yet (that backend does not exist): the daemons
share one SQLite file, which the store supports for processes on one
machine. Ends with "total: N passed, N failed" and exits non-zero on a
failure. Every process it starts is stopped at the end; the folder is
removed unless a check failed.
"""
import json
import os
import re
import shutil
import signal
import socket
import sqlite3
import subprocess
import sys
import tempfile
import threading
import time
import urllib.error
import urllib.request

BUILD = sys.argv[1] if len(sys.argv) > 1 else "build"
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
JOBS = int(os.environ.get("CLUSTER_JOBS", "1000"))
STUDY_EVERY = 10  # every 10th job is a 5-variant study
LEASE_MS = 2000
MAX_ATTEMPTS = 5
N_DAEMONS = 3

passed = failed = 0
procs = []


def check(cond, what):
    global passed, failed
    if cond:
        passed += 1
    else:
        failed += 1
        print("FAIL cluster: " + what, flush=True)


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def start_daemon(work, k):
    log = open(os.path.join(work, "d%d.log" % k), "ab")
    out = os.path.join(work, "d%d.out" % k)
    args = [os.path.join(ROOT, BUILD, "cfacsd"), "--listen", "127.0.0.1:0",
            "--workers", "2", "--db", os.path.join(work, "cfacs.db"),
            "--lease-ms", str(LEASE_MS), "--max-attempts", str(MAX_ATTEMPTS)]
    if os.geteuid() == 0:
        args.append("--allow-root")
    p = subprocess.Popen(args, stdout=open(out, "wb"), stderr=log)
    procs.append(p)
    for _ in range(100):
        m = re.search(rb"listening http://127.0.0.1:(\d+)", open(out, "rb").read())
        if m:
            return p, int(m.group(1))
        time.sleep(0.05)
    raise SystemExit("cluster: daemon %d did not start" % k)


def owner_of(work, k):
    text = open(os.path.join(work, "d%d.log" % k), "rb").read().decode()
    m = re.search(r"owner=(cfacsd-[0-9a-f]+)", text)
    return m.group(1) if m else ""


def start_nginx(work, ports):
    nginx = shutil.which("nginx") or "/usr/sbin/nginx"
    port = free_port()
    for d in ("body", "proxy", "fastcgi", "uwsgi", "scgi"):
        os.makedirs(os.path.join(work, d), exist_ok=True)
    servers = "".join("        server 127.0.0.1:%d max_fails=0;\n" % p for p in ports)
    conf = """worker_processes 1;
pid %(w)s/nginx.pid;
error_log %(w)s/nginx-error.log;
events { worker_connections 512; }
http {
    access_log %(w)s/nginx-access.log;
    client_body_temp_path %(w)s/body;
    proxy_temp_path %(w)s/proxy;
    fastcgi_temp_path %(w)s/fastcgi;
    uwsgi_temp_path %(w)s/uwsgi;
    scgi_temp_path %(w)s/scgi;
    client_max_body_size 16m;
    upstream cfacs {
        least_conn;
%(servers)s        keepalive 16;
    }
    server {
        listen 127.0.0.1:%(port)d;
        location / {
            proxy_pass http://cfacs;
            proxy_http_version 1.1;
            proxy_set_header Connection "";
            proxy_set_header Host $http_host;
            proxy_next_upstream error timeout http_503;
            proxy_next_upstream_tries 3;
        }
    }
}
""" % {"w": work, "servers": servers, "port": port}
    path = os.path.join(work, "nginx.conf")
    open(path, "w").write(conf)
    subprocess.run([nginx, "-p", work, "-c", path], check=True,
                   stderr=subprocess.DEVNULL)
    return port


def stop_nginx(work):
    pid_file = os.path.join(work, "nginx.pid")
    try:
        pid = int(open(pid_file).read().strip())
        os.kill(pid, signal.SIGQUIT)
        for _ in range(50):
            os.kill(pid, 0)
            time.sleep(0.1)
    except (OSError, ValueError):
        pass


def request(port, method, path, body=None, key=None):
    data = json.dumps(body).encode() if body is not None else None
    rq = urllib.request.Request("http://127.0.0.1:%d%s" % (port, path), data=data,
                                method=method)
    rq.add_header("Content-Type", "application/json")
    if key:
        rq.add_header("Idempotency-Key", key)
    try:
        with urllib.request.urlopen(rq, timeout=30) as r:
            return r.status, json.loads(r.read() or b"null")
    except urllib.error.HTTPError as e:
        return e.code, None
    except (urllib.error.URLError, OSError):
        return 0, None


def job_body(k, airfoil):
    eps = 0.004 + 0.0001 * (k % 50)
    recipe = {"steps": [{"surface": "upper", "epsilon": eps},
                        {"surface": "lower", "epsilon": eps}]}
    body = {"airfoil": airfoil, "recipe": recipe, "name": "cluster-%d" % k}
    if k % STUDY_EVERY == 0:
        body["sweep"] = {"/steps/0/epsilon": [eps * (1 + 0.2 * j) for j in range(5)]}
    return body


def submit(port, airfoil, ids, first, step):
    for k in range(first, JOBS, step):
        # a POST whose answer was lost (its daemon killed) is sent again
        # under the same key: it then names the job it created
        for _ in range(20):
            st, doc = request(port, "POST", "/v1/jobs", job_body(k, airfoil),
                              "cluster-%d" % k)
            if st == 202:
                ids[k] = doc["id"]
                break
            time.sleep(0.2)  # 503 (queue full) or a daemon being killed


def store_count(db, sql):
    c = sqlite3.connect("file:%s?mode=ro" % db, uri=True, timeout=10)
    try:
        return c.execute(sql).fetchone()[0]
    finally:
        c.close()


def main():
    work = tempfile.mkdtemp(prefix="cfacs-cluster-")
    t0 = time.time()
    try:
        run(work)
    finally:
        stop_nginx(work)
        for p in procs:
            if p.poll() is None:
                try:
                    os.kill(p.pid, signal.SIGCONT)
                    p.terminate()
                    p.wait(20)
                except (OSError, subprocess.TimeoutExpired):
                    p.kill()
        if failed:
            print("cluster: logs kept in %s" % work)
        else:
            shutil.rmtree(work, ignore_errors=True)
    print("cluster: %.1f s" % (time.time() - t0))
    print("cluster: %d passed, %d failed" % (passed, failed))
    print("total: %d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


def run(work):
    daemons = [start_daemon(work, k) for k in range(N_DAEMONS)]
    owners = [owner_of(work, k) for k in range(N_DAEMONS)]
    port = start_nginx(work, [p for _, p in daemons])
    db = os.path.join(work, "cfacs.db")
    text = open(os.path.join(ROOT, "tests/data/airfoils/sc20714.dat")).read()
    airfoil = {"text": text}
    ids = [None] * JOBS
    total = sum(5 if k % STUDY_EVERY == 0 else 1 for k in range(JOBS))
    threads = [threading.Thread(target=submit, args=(port, airfoil, ids, i, 4))
               for i in range(4)]
    for t in threads:
        t.start()

    # kill -9 of daemon 1 (index 0) once a fifth of the variants are done
    end = time.time() + 120
    while time.time() < end and store_count(db, "SELECT count(*) FROM variants"
                                            " WHERE state = 2") < total // 5:
        time.sleep(0.05)
    daemons[0][0].kill()
    daemons[0][0].wait()
    # SIGSTOP of daemon 2 (index 1) for twice the lease, while it holds
    # leases
    held_sql = ("SELECT count(*) FROM variants WHERE state = 1"
                " AND lease_owner = '%s'" % owners[1])
    end = time.time() + 20
    held = 0
    while True:  # stopped first, then counted: the count cannot change
        os.kill(daemons[1][0].pid, signal.SIGSTOP)
        stopped_log = os.path.getsize(os.path.join(work, "d1.log"))
        held = store_count(db, held_sql)
        c = sqlite3.connect("file:%s?mode=ro" % db, uri=True, timeout=10)
        held_pairs = set(c.execute("SELECT job_id, k FROM variants WHERE"
                                   " state = 1 AND lease_owner = ?",
                                   (owners[1],)).fetchall())
        c.close()
        if held > 0 or time.time() > end:
            break
        os.kill(daemons[1][0].pid, signal.SIGCONT)
        time.sleep(0.02)
    time.sleep(2 * LEASE_MS / 1000 + 0.5)
    os.kill(daemons[1][0].pid, signal.SIGCONT)
    for t in threads:
        t.join()
    check(all(ids), "every job accepted through nginx (%d of %d)"
          % (sum(1 for i in ids if i), JOBS))

    # every job ends
    states = {}
    end = time.time() + 300
    while time.time() < end:
        done = store_count(db, "SELECT count(*) FROM jobs WHERE state IN (2, 3, 4)")
        if done >= JOBS:
            break
        time.sleep(0.2)
    c = sqlite3.connect("file:%s?mode=ro" % db, uri=True, timeout=10)
    for jid, st, dn, tot in c.execute("SELECT id, state, done, total FROM jobs"):
        states[jid] = (st, dn, tot)
    max_att = c.execute("SELECT max(attempts) FROM variants").fetchone()[0]
    n_var = c.execute("SELECT count(*) FROM variants").fetchone()[0]
    c.close()
    ok = [j for j in ids if j and states.get(j, (0, 0, 1))[0] == 2
          and states[j][1] == states[j][2]]
    check(len(ok) == JOBS, "every job succeeded with done == total (%d of %d)"
          % (len(ok), JOBS))
    check(n_var == total, "%d variants stored, %d submitted" % (n_var, total))
    check(max_att is not None and max_att <= MAX_ATTEMPTS,
          "attempts at most %d (max %s)" % (MAX_ATTEMPTS, max_att))

    # the daemons stop (SIGTERM, drain), so their logs are complete
    for p, _ in daemons[1:]:
        p.terminate()
    exits = [p.wait(60) for p, _ in daemons[1:]]
    check(exits == [0, 0], "the daemons that lived exit 0 on SIGTERM %s" % exits)

    # exactly once, from the logs of all daemons
    written = {}
    writer_of = {}
    per_daemon = [0] * N_DAEMONS
    refused_late = 0
    rx = re.compile(r" variant job=(\S+) variant=(\d+) attempt=\d+ outcome=\S+ written=(\S+)")
    for k in range(N_DAEMONS):
        raw = open(os.path.join(work, "d%d.log" % k), "rb").read()
        for pos, line in enumerate(raw.decode(errors="replace").splitlines()):
            m = rx.search(line)
            if not m:
                continue
            if m.group(3) == "yes":
                key = (m.group(1), int(m.group(2)))
                written[key] = written.get(key, 0) + 1
                writer_of[key] = k
                per_daemon[k] += 1
        if k == 1:
            late = raw[stopped_log:].decode(errors="replace")
            refused_late = sum(1 for l in late.splitlines()
                               if rx.search(l) and rx.search(l).group(3) != "yes")
    twice = sum(1 for v in written.values() if v > 1)
    c = sqlite3.connect("file:%s?mode=ro" % db, uri=True, timeout=10)
    stored = c.execute("SELECT count(*) FROM variants WHERE state = 2").fetchone()[0]
    c.close()
    # a daemon logs its results after their commit, so the one killed -9
    # may have committed a batch it never logged
    check(stored == total and twice == 0,
          "every variant has its result (%d of %d) and none was written twice"
          " (%d); %d committed results unlogged (the kill -9)"
          % (stored, total, twice, total - len(written)))
    # a variant daemon 2 held at the stop and another daemon finished:
    # daemon 2's result for it came late and must have been refused. (If
    # daemon 2 was stopped inside a commit, it held the store's write lock
    # and nobody could take its variants over: then none qualifies.)
    taken = sum(1 for jk in held_pairs if writer_of.get(jk, 1) != 1)
    check(taken == 0 or refused_late >= 1,
          "daemon 2 held %d leases at SIGSTOP, %d finished by others; %d late"
          " results refused" % (held, taken, refused_late))
    check(all(n > 0 for n in per_daemon[1:]),
          "work spread over the daemons that lived")
    reports = sum(open(os.path.join(work, "d%d.log" % k), "rb").read()
                  .count(marker) for k in range(N_DAEMONS)
                  for marker in (b"ERROR: AddressSanitizer", b"runtime error:",
                                 b"ERROR: LeakSanitizer"))
    check(reports == 0, "%d sanitizer reports in the daemons' logs" % reports)
    print("cluster: %d jobs (%d variants); results written per daemon: %s"
          " (daemon 1 killed -9 at a fifth, daemon 2 stopped %.1f s holding %d"
          " leases, %d taken over, %d late results refused)"
          % (JOBS, total, " / ".join(str(n) for n in per_daemon),
             2 * LEASE_MS / 1000 + 0.5, held, taken, refused_late), flush=True)


if __name__ == "__main__":
    sys.exit(main())

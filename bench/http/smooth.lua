-- smooth.lua - wrk script of `make bench-http` (scripts/bench-http.sh).
--
--   wrk -t T -c C -d 10s --latency -s bench/http/smooth.lua \
--       http://127.0.0.1:PORT/v1/smooth -- BODY.json
--
-- Every request is the same POST of BODY.json (the request body written by
-- `build/bench-inproc --body-out`) with Content-Type application/json. The
-- request is built once per thread, so wrk sends it from a static buffer
-- and runs no Lua per request or response. When the run ends, one
-- machine-readable line is printed from wrk's summary and latency objects
-- (latency in ms; p50/p99 from wrk's histogram):
--
--   wrk-result requests=N duration_s=S rps=R p50_ms=.. p90_ms=.. p99_ms=..
--     mean_ms=.. stdev_ms=.. max_ms=.. bytes=.. errors_connect=..
--     errors_read=.. errors_write=.. errors_status=.. errors_timeout=..
--
-- errors_status counts answers that were not 2xx or 3xx.

local function read_body(path)
   local f, err = io.open(path, "rb")
   if not f then
      error("smooth.lua: cannot open body file: " .. tostring(err))
   end
   local body = f:read("*a")
   f:close()
   return body
end

-- wrk calls init(args) in each thread before it builds that thread's
-- request from wrk.method, wrk.headers and wrk.body.
function init(args)
   local path = args[1] or os.getenv("CFACS_BENCH_BODY")
   if not path then
      error("smooth.lua: pass the body file after --, or set CFACS_BENCH_BODY")
   end
   wrk.method = "POST"
   wrk.body = read_body(path)
   wrk.headers["Content-Type"] = "application/json"
end

function done(summary, latency, requests)
   local secs = summary.duration / 1e6
   local e = summary.errors
   io.write(string.format(
      "wrk-result requests=%d duration_s=%.3f rps=%.1f p50_ms=%.3f " ..
      "p90_ms=%.3f p99_ms=%.3f mean_ms=%.3f stdev_ms=%.3f max_ms=%.3f " ..
      "bytes=%d errors_connect=%d errors_read=%d errors_write=%d " ..
      "errors_status=%d errors_timeout=%d\n",
      summary.requests, secs, summary.requests / secs,
      latency:percentile(50) / 1e3, latency:percentile(90) / 1e3,
      latency:percentile(99) / 1e3, latency.mean / 1e3,
      latency.stdev / 1e3, latency.max / 1e3, summary.bytes,
      e.connect, e.read, e.write, e.status, e.timeout))
end

// api.js - the dashboard's only way to the daemon: fetch() on the public
// REST API (docs/http-api.md). JSON in and out, problem+json errors turned
// into ApiError (with the field pointers of a 422), and a 503 answered
// with Retry-After retried politely: after the delay the server asked
// for, at most MAX_RETRIES times, telling the page while it waits.
//
// The base URL is the page's own origin, or the one named by ?api=URL, so
// that a page served elsewhere can use a daemon started with
// --cors-origins listing that page's origin. A daemon started with
// --tokens asks for `Authorization: Bearer`: the token is typed into the
// page and kept in sessionStorage (this tab only, never in the URL).

const MAX_RETRIES = 4;
const MAX_WAIT_S = 30;

export class ApiError extends Error {
    // status: HTTP status (0: no answer); problem: the problem document
    // when there was one, else null.
    constructor(status, problem, message) {
        super(message);
        this.status = status;
        this.problem = problem;
    }

    // The field errors [{pointer, message}] of a problem document.
    get fieldErrors() {
        return (this.problem && Array.isArray(this.problem.errors))
            ? this.problem.errors : [];
    }
}

function sleep(ms, signal) {
    return new Promise((resolve, reject) => {
        const t = setTimeout(resolve, ms);
        if (signal)
            signal.addEventListener('abort', () => {
                clearTimeout(t);
                reject(new DOMException('aborted', 'AbortError'));
            }, { once: true });
    });
}

// Seconds to wait from a Retry-After value (delta seconds or an HTTP
// date), clamped to 1..MAX_WAIT_S.
export function retryAfterSeconds(value) {
    if (value == null)
        return 1;
    let s = Number(value);
    if (!Number.isFinite(s)) {
        const t = Date.parse(value);
        s = Number.isFinite(t) ? (t - Date.now()) / 1000 : 1;
    }
    return Math.min(MAX_WAIT_S, Math.max(1, Math.ceil(s)));
}

export class Api {
    // base: "" for the page's origin, else an absolute URL. onWait(seconds,
    // attempt) is called before each polite retry, and with seconds 0 once
    // a retried request has its answer.
    constructor(base, onWait) {
        this.base = (base || '').replace(/\/+$/, '');
        this.onWait = onWait || (() => {});
        this.token = '';
    }

    // The bearer token sent with every request ('' for none).
    setToken(token) {
        this.token = (token || '').trim();
    }

    // One request: returns {status, headers, body} where body is parsed
    // JSON for JSON answers and text otherwise. Throws ApiError for any
    // status >= 400 (after the retries of a 503).
    async request(method, path, { body, accept, headers, signal } = {}) {
        const init = { method, headers: { ...(headers || {}) }, signal };
        if (this.token)
            init.headers.Authorization = `Bearer ${this.token}`;
        if (body !== undefined) {
            init.headers['Content-Type'] = 'application/json';
            init.body = typeof body === 'string' ? body : JSON.stringify(body);
        }
        if (accept)
            init.headers.Accept = accept;
        for (let attempt = 0; ; attempt++) {
            let resp;
            try {
                resp = await fetch(this.base + path, init);
            } catch (e) {
                if (e.name === 'AbortError')
                    throw e;
                throw new ApiError(0, null, `no answer from the daemon: ${e.message}`);
            }
            if (resp.status === 503 && attempt < MAX_RETRIES &&
                resp.headers.has('Retry-After')) {
                const s = retryAfterSeconds(resp.headers.get('Retry-After'));
                this.onWait(s, attempt + 1);
                await sleep(s * 1000, signal);
                continue;
            }
            const type = resp.headers.get('Content-Type') || '';
            const isJson = /^application\/(problem\+)?json/.test(type);
            const text = await resp.text();
            let parsed = text;
            if (isJson && text) {
                try {
                    parsed = JSON.parse(text);
                } catch (e) {
                    throw new ApiError(resp.status, null, `bad JSON from the daemon: ${e.message}`);
                }
            }
            if (attempt > 0)
                this.onWait(0, attempt); // answered after waiting
            if (resp.status >= 400) {
                const problem = isJson && parsed && typeof parsed === 'object' ? parsed : null;
                const msg = problem
                    ? `${problem.title || 'Error'}${problem.detail ? ': ' + problem.detail : ''}`
                    : `HTTP ${resp.status}`;
                throw new ApiError(resp.status, problem, msg);
            }
            return { status: resp.status, headers: resp.headers, body: parsed };
        }
    }

    presets() { return this.request('GET', '/v1/presets'); }
    curvature(airfoil, signal) {
        return this.request('POST', '/v1/curvature', { body: { airfoil }, signal });
    }
    smooth(airfoil, recipe, signal) {
        return this.request('POST', '/v1/smooth', { body: { airfoil, recipe }, signal });
    }
    smoothSelig(airfoil, recipe) {
        return this.request('POST', '/v1/smooth', { body: { airfoil, recipe }, accept: 'text/plain' });
    }
    compare(airfoil, step, methods, signal) {
        return this.request('POST', '/v1/compare', { body: { airfoil, step, methods }, signal });
    }
    // A job; the Idempotency-Key makes a retried POST create one job only.
    submitJob(body) {
        const key = 'dash-' + Math.random().toString(36).slice(2) + Date.now().toString(36);
        return this.request('POST', '/v1/jobs', { body, headers: { 'Idempotency-Key': key } });
    }
    job(id) { return this.request('GET', `/v1/jobs/${encodeURIComponent(id)}`); }
    jobResult(id) { return this.request('GET', `/v1/jobs/${encodeURIComponent(id)}/result`); }
    variant(id, k) {
        return this.request('GET', `/v1/jobs/${encodeURIComponent(id)}/variants/${k}`);
    }
    cancelJob(id) { return this.request('DELETE', `/v1/jobs/${encodeURIComponent(id)}`); }
}

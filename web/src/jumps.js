// jumps.js - the third-derivative jumps of a surface, computed in the page
// from what the API returns: the not-a-knot cubic spline through the
// points (t_i, y_i), t = x^abar in the normalized frame (abar the step's
// alpha_bar), the same representation as the core's (core/README.md); its
// third derivative is constant on each interval, and the jump at knot t_i
// is the difference of the values on either side. CFACS bounds each jump
// after smoothing between 0 and the jump before (same sign, no larger),
// so the "before" jumps are also the bounds of the "after" ones.

// (x, y) of the caller's frame in the normalized frame of the document's
// transform: translate by (dx, dy), rotate counter-clockwise by
// rotation_rad, scale.
export function normalized(points, tr) {
    const c = Math.cos(tr.rotation_rad), s = Math.sin(tr.rotation_rad);
    return points.map(([x, y]) => {
        const X = x + tr.dx, Y = y + tr.dy;
        return [(c * X - s * Y) * tr.scale, (s * X + c * Y) * tr.scale];
    });
}

// Second derivatives M of the not-a-knot cubic interpolant of (t, y), n >= 4
// strictly increasing t: the tridiagonal system for M_1 .. M_{n-2} with
// M_0 and M_{n-1} eliminated by the not-a-knot conditions, solved by the
// Thomas algorithm. null when n < 4 or t is not increasing.
function secondDerivatives(t, y) {
    const n = t.length;
    if (n < 4)
        return null;
    const h = [];
    for (let i = 0; i < n - 1; i++) {
        h.push(t[i + 1] - t[i]);
        if (!(h[i] > 0))
            return null;
    }
    const m = n - 2; // unknowns M_1 .. M_{n-2}
    const a = new Float64Array(m), b = new Float64Array(m), c = new Float64Array(m),
        r = new Float64Array(m);
    for (let k = 0; k < m; k++) {
        const i = k + 1;
        a[k] = h[i - 1];
        b[k] = 2 * (h[i - 1] + h[i]);
        c[k] = h[i];
        r[k] = 6 * ((y[i + 1] - y[i]) / h[i] - (y[i] - y[i - 1]) / h[i - 1]);
    }
    // not-a-knot at t_1: M_0 = ((h0 + h1) M_1 - h0 M_2) / h1
    b[0] = (h[0] + h[1]) * (h[0] + 2 * h[1]) / h[1];
    c[0] = (h[1] - h[0]) * (h[1] + h[0]) / h[1];
    // and at t_{n-2}
    const p = h[n - 3], q = h[n - 2];
    a[m - 1] = (p - q) * (p + q) / p;
    b[m - 1] = (p + q) * (2 * p + q) / p;
    for (let k = 1; k < m; k++) {
        const w = a[k] / b[k - 1];
        b[k] -= w * c[k - 1];
        r[k] -= w * r[k - 1];
    }
    const M = new Float64Array(n);
    M[m] = r[m - 1] / b[m - 1];
    for (let k = m - 2; k >= 0; k--)
        M[k + 1] = (r[k] - c[k] * M[k + 2]) / b[k];
    M[0] = ((h[0] + h[1]) * M[1] - h[0] * M[2]) / h[1];
    M[n - 1] = ((q + p) * M[n - 2] - q * M[n - 3]) / p;
    return { M, h };
}

// The jumps of the third derivative at the knots t_2 .. t_{n-3} (0-based;
// the not-a-knot conditions make the ones at t_1 and t_{n-2} zero):
// {x: the knots' x, j: the jumps}, or null when the spline is not defined.
export function thirdDerivativeJumps(points, abar) {
    const t = points.map((p) => Math.pow(Math.max(0, p[0]), abar));
    const y = points.map((p) => p[1]);
    const s = secondDerivatives(t, y);
    if (!s)
        return null;
    const d3 = [];
    for (let i = 0; i < t.length - 1; i++)
        d3.push((s.M[i + 1] - s.M[i]) / s.h[i]);
    const x = [], j = [];
    for (let i = 2; i <= t.length - 3; i++) {
        x.push(points[i][0]);
        j.push(d3[i] - d3[i - 1]);
    }
    return { x, j };
}

// The jump series of both surfaces of a result, before (the input, from
// its analysis document) and after: [{surface, x, before, after}], for
// each surface a step treated (its last upper/lower step gives abar).
// A surface whose points, taken to the normalized frame, do not match
// the document's x (an unexpected frame) is left out.
export function jumpSeries(input, result) {
    const out = [];
    for (const surface of ['upper', 'lower']) {
        const steps = (result.steps || []).filter((s) => s.surface === surface &&
            typeof s.alpha_bar === 'number');
        if (!steps.length)
            continue;
        const abar = steps[steps.length - 1].alpha_bar;
        const after = normalized(result.airfoil[surface], result.airfoil.transform);
        const before = normalized(input.airfoil[surface], input.airfoil.transform);
        const xs = result.curvature[surface].x;
        const ok = after.length === xs.length && before.length === after.length &&
            after.every((p, i) => Math.abs(p[0] - xs[i]) <= 1e-9);
        if (!ok)
            continue;
        const jb = thirdDerivativeJumps(before, abar);
        const ja = thirdDerivativeJumps(after, abar);
        if (jb && ja)
            out.push({ surface, x: ja.x, before: jb.j, after: ja.j });
    }
    return out;
}

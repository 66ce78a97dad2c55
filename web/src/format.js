// format.js - the downloads the page writes itself: numbers in the same
// shortest round-trip layout as the daemon and `cfacs` (api/numfmt.h), a
// Lednicer file from a result document (the layout of api/airfoil_io.c's
// writer), and a short Markdown report of a run. The Selig file is not
// written here: the page asks the daemon for it (Accept: text/plain).

// v in the layout of api/numfmt.h: the shortest digits that read back to
// v (JavaScript's own shortest digits, taken from toExponential()),
// written plain for 1e-5 <= |v| < 1e16 and as d.ddde[+-]XX otherwise;
// "-0" for negative zero. Throws on a value that is not finite.
export function shortest(v) {
    if (!Number.isFinite(v))
        throw new RangeError(`not a finite number: ${v}`);
    if (v === 0)
        return Object.is(v, -0) ? '-0' : '0';
    const sign = v < 0 ? '-' : '';
    const [mant, expText] = Math.abs(v).toExponential().split('e');
    const digits = mant.replace('.', '');
    const x = Number(expText);
    if (x >= -5 && x <= 15) {
        if (x < 0)
            return sign + '0.' + '0'.repeat(-x - 1) + digits;
        if (digits.length <= x + 1)
            return sign + digits + '0'.repeat(x + 1 - digits.length);
        return sign + digits.slice(0, x + 1) + '.' + digits.slice(x + 1);
    }
    const e = Math.abs(x) < 10 ? '0' + Math.abs(x) : String(Math.abs(x));
    const m = digits.length > 1 ? digits[0] + '.' + digits.slice(1) : digits;
    return `${sign}${m}e${x < 0 ? '-' : '+'}${e}`;
}

// The Lednicer file of a result document: title line, "NU. NL.", a blank
// line, the upper surface LE -> TE, a blank line, the lower surface.
// title is the title line exactly as the daemon writes it (the first
// line of its Selig answer), or null for an airfoil without a name.
export function lednicer(doc, title) {
    const a = doc.airfoil;
    const out = [];
    if (title)
        out.push(title + '\n');
    out.push(`${a.upper.length}. ${a.lower.length}.\n\n`);
    for (const [x, y] of a.upper)
        out.push(`${shortest(x)} ${shortest(y)}\n`);
    out.push('\n');
    for (const [x, y] of a.lower)
        out.push(`${shortest(x)} ${shortest(y)}\n`);
    return out.join('');
}

function cell(v) {
    if (v === null || v === undefined)
        return '-';
    if (typeof v === 'number')
        return Number.isInteger(v) ? String(v) : v.toPrecision(4);
    return String(v).replace(/\|/g, '\\|');
}

// A Markdown report of a run: the recipe, one row per step, the geometry
// summary and the warnings.
export function report(doc, recipe) {
    const s = doc.summary;
    const lines = [
        `# CFACS smoothing report: ${doc.airfoil.name || '(unnamed airfoil)'}`,
        '',
        'Recipe:',
        '',
        '```json',
        JSON.stringify(recipe, null, 2),
        '```',
        '',
        '## Steps',
        '',
        '| # | surface | method | outcome | epsilon target | epsilon achieved | theta | n0 | max change | roughness before | roughness after | extrema before | extrema after |',
        '|---|---|---|---|---|---|---|---|---|---|---|---|---|',
    ];
    (doc.steps || []).forEach((st, k) => {
        lines.push('| ' + [k, st.surface, st.method, st.outcome, st.epsilon_target,
            st.epsilon_achieved, st.theta, st.n0, st.max_abs_change,
            st.roughness_before, st.roughness_after, st.curvature_extrema_before,
            st.curvature_extrema_after].map(cell).join(' | ') + ' |');
    });
    lines.push('', '## Geometry', '', '| | before | after |', '|---|---|---|');
    for (const key of ['max_thickness', 'max_thickness_x', 'max_camber', 'max_camber_x',
        'le_radius', 'te_thickness', 'te_angle_deg', 'area'])
        lines.push(`| ${key} | ${cell(s.before[key])} | ${cell(s.after[key])} |`);
    lines.push('', `Largest point displacement: ${cell(s.max_abs_change)} (chords).`, '');
    if (doc.warnings.length) {
        lines.push('## Warnings', '');
        for (const w of doc.warnings)
            lines.push(`- ${w}`);
        lines.push('');
    }
    return lines.join('\n');
}

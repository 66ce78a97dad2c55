// recipe.js - the recipe the page builds: a list of steps, each the JSON
// object of openapi.yaml's RecipeStep holding only the fields the user
// set (the daemon fills the defaults and validates everything), and its
// round trip through the page's URL (#recipe=...&example=...&job=...,
// the last the trade study on screen), so that a view can be shared and
// reloaded.

export const SURFACES = ['upper', 'lower', 'le'];
export const METHODS = ['cfacs', 'smoothing_spline', 'cdisc'];

// The log10 range of the epsilon slider (percent of chord).
export const EPS_LOG_MIN = -5;
export const EPS_LOG_MAX = 0;

export function defaultStep(surface = 'upper') {
    if (surface === 'le')
        return { surface: 'le', epsilon: 0.001 };
    return { surface, epsilon: surface === 'upper' ? 0.001 : 0.01, segment: [0, 1] };
}

// The fields a step of this kind can hold; a change of surface or method
// drops the others (the daemon would reject them).
const FIELDS = {
    le: ['surface', 'epsilon', 'fix_le_point', 'beta', 'delta'],
    cfacs: ['surface', 'method', 'epsilon', 'segment', 'thickness', 'knot_reduction',
        'alpha_bar', 'tau0', 'tau'],
    smoothing_spline: ['surface', 'method', 'epsilon', 'segment', 'thickness', 'alpha_bar'],
    cdisc: ['surface', 'method', 'epsilon', 'segment', 'thickness', 'alpha_bar', 'lambda',
        'sweeps', 'param', 'rescale_thickness'],
};

export function kindOf(step) {
    return step.surface === 'le' ? 'le' : (step.method || 'cfacs');
}

// A copy of step keeping only the fields its kind takes; a thickness
// object loses the members its method does not take.
export function prune(step) {
    const out = {};
    for (const f of FIELDS[kindOf(step)])
        if (step[f] !== undefined)
            out[f] = step[f];
    if (out.method === 'cfacs')
        delete out.method; // the default, kept out of URLs and documents
    if (out.thickness) {
        const t = { ...out.thickness };
        const m = kindOf(step);
        if (m !== 'cfacs')
            delete t.mode;
        if (m !== 'smoothing_spline')
            delete t.hold;
        out.thickness = t;
    }
    return out;
}

export function recipeOf(steps) {
    return { steps: steps.map(prune) };
}

// Reads "#recipe=<json>&example=<name>&job=<id>" (or the same as a query
// string): {steps, example, job}, each null when absent or unreadable.
export function readUrl(loc) {
    const params = new URLSearchParams((loc.hash || '').replace(/^#/, ''));
    const query = new URLSearchParams(loc.search || '');
    const get = (k) => params.get(k) ?? query.get(k);
    let steps = null;
    const r = get('recipe');
    if (r) {
        try {
            const doc = JSON.parse(r);
            if (doc && Array.isArray(doc.steps) && doc.steps.length &&
                doc.steps.every((s) => s && typeof s === 'object' && SURFACES.includes(s.surface)))
                steps = doc.steps;
        } catch (e) {
            steps = null;
        }
    }
    const job = get('job');
    return { steps, example: get('example'), job: job && /^[A-Za-z0-9-]{1,64}$/.test(job) ? job : null };
}

export function writeUrl(steps, example, job) {
    const p = new URLSearchParams();
    p.set('recipe', JSON.stringify(recipeOf(steps)));
    if (example)
        p.set('example', example);
    if (job)
        p.set('job', job);
    return '#' + p.toString();
}

// A list of numbers from "0.3, 0.6" (NaN entries kept, for the daemon to
// point at).
export function parseList(text) {
    return text.split(/[\s,;]+/).filter((t) => t !== '').map(Number);
}

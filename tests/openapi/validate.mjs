#!/usr/bin/env node
// validate.mjs - checks responses recorded from the running daemon against
// openapi.yaml (the contract, docs/http-api.md, in machine form).
//
// Usage: node validate.mjs [--spec FILE] [--require-coverage] DIR
//
// DIR holds one JSON file per response (any name ending in .json, in DIR
// or below it), as the C integration tests write them:
//   {"method": "POST", "route": "/v1/jobs/{id}", "status": 202,
//    "content_type": "application/json",
//    "headers": {"location": "...", ...},   (lower-case names)
//    "body": <the parsed JSON value, or a string for other bodies>}
// "route" is the spec's path template; null stands for a path the spec
// does not list (answered per x-unrouted-responses). For a response
// without a body, content_type and body are null or left out.
//
// Each record is checked: the operation exists (or, for a listed path with
// another method, the x-unrouted "other-method" answer applies, with Allow
// naming exactly the listed methods); the status is documented (exact,
// then NXX, then default); the content type (parameters dropped) is
// documented for that response; the body validates against its schema
// (Ajv, JSON Schema 2020-12, formats checked); every required header is
// present and every documented header present matches its schema; a
// problem document's "status" equals the HTTP status and its "request_id"
// the X-Request-Id header. --require-coverage also fails when an
// operation (or x-unrouted case) of the spec has no record.
//
// Prints one line per failing record, then
// "validate-responses: N records, N passed, N failed" and "N passed,
// N failed" (records, plus one check for coverage when asked). Exits 0
// when everything passed, 1 on any failure or when DIR holds no record,
// 2 on bad usage or an unreadable or inconsistent spec.

import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import YAML from 'yaml';
import Ajv2020 from 'ajv/dist/2020.js';
import addFormats from 'ajv-formats';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const SPEC_ID = 'https://cfacs.invalid/openapi.yaml'; // a name, never fetched
const METHODS = ['get', 'put', 'post', 'delete', 'options', 'head', 'patch',
                 'trace'];
const MAX_ERRORS = 8; // ajv errors shown per record

function usage(msg) {
    if (msg)
        console.error(`validate-responses: ${msg}`);
    console.error('usage: node validate.mjs [--spec FILE] ' +
                  '[--require-coverage] DIR');
    process.exit(2);
}

function parseArgs(argv) {
    const opt = { spec: path.join(HERE, '..', '..', 'openapi.yaml'),
                  coverage: false, dir: null };
    for (let i = 0; i < argv.length; i++) {
        const a = argv[i];
        if (a === '--require-coverage')
            opt.coverage = true;
        else if (a === '--spec' && i + 1 < argv.length)
            opt.spec = argv[++i];
        else if (a.startsWith('-'))
            usage(`unknown option ${a}`);
        else if (opt.dir === null)
            opt.dir = a;
        else
            usage('only one directory');
    }
    if (opt.dir === null)
        usage('no directory given');
    return opt;
}

// ------------------------------------------------------------ the spec

function escapeToken(t) {
    return String(t).replace(/~/g, '~0').replace(/\//g, '~1');
}

function unescapeToken(t) {
    return t.replace(/~1/g, '/').replace(/~0/g, '~');
}

// The value at a '#/a/b' pointer of the spec, or undefined.
function atPointer(spec, ptr) {
    if (ptr === '#')
        return spec;
    if (!ptr.startsWith('#/'))
        return undefined;
    let v = spec;
    for (const tok of ptr.slice(2).split('/')) {
        if (v === null || typeof v !== 'object')
            return undefined;
        v = v[unescapeToken(decodeURIComponent(tok))];
    }
    return v;
}

// Follows local $refs (and x-unrouted's plain reference strings) from
// {obj, ptr} to the object they name; throws on a dangling one.
function follow(spec, obj, ptr) {
    for (let n = 0; n < 32; n++) {
        let ref = null;
        if (typeof obj === 'string' && obj.startsWith('#/'))
            ref = obj;
        else if (obj && typeof obj === 'object' && typeof obj.$ref === 'string')
            ref = obj.$ref;
        if (ref === null)
            return { obj, ptr };
        const next = atPointer(spec, ref);
        if (next === undefined)
            throw new Error(`${ptr}: unresolved reference ${ref}`);
        obj = next;
        ptr = ref;
    }
    throw new Error(`${ptr}: reference loop`);
}

// Every x-req id: must look like R-AREA-NNN (or a list of them) and be
// unique in the file. Returns a list of problems.
function checkReqIds(spec) {
    const seen = new Map();
    const problems = [];
    const walk = (v, ptr) => {
        if (Array.isArray(v)) {
            v.forEach((e, i) => walk(e, `${ptr}/${i}`));
            return;
        }
        if (v === null || typeof v !== 'object')
            return;
        for (const [k, e] of Object.entries(v)) {
            const p = `${ptr}/${escapeToken(k)}`;
            if (k === 'x-req') {
                const ids = Array.isArray(e) ? e : [e];
                for (const id of ids) {
                    if (typeof id !== 'string' || !/^R-[A-Z]+-[0-9]{3}$/.test(id))
                        problems.push(`${p}: bad x-req id ${JSON.stringify(id)}`);
                    else if (seen.has(id))
                        problems.push(`${p}: x-req ${id} also at ${seen.get(id)}`);
                    else
                        seen.set(id, p);
                }
            } else {
                walk(e, p);
            }
        }
    };
    walk(spec, '#');
    return problems;
}

// Every key starting with "x-" anywhere in the spec, so that Ajv's strict
// mode accepts them as annotations inside schemas.
function extensionKeys(spec) {
    const keys = new Set();
    const walk = (v) => {
        if (Array.isArray(v))
            v.forEach(walk);
        else if (v && typeof v === 'object')
            for (const [k, e] of Object.entries(v)) {
                if (k.startsWith('x-'))
                    keys.add(k);
                walk(e);
            }
    };
    walk(spec);
    return [...keys];
}

function loadSpec(file) {
    let spec;
    try {
        spec = YAML.parse(fs.readFileSync(file, 'utf8'));
    } catch (e) {
        usage(`cannot read ${file}: ${e.message}`);
    }
    if (!spec || typeof spec !== 'object' || !spec.paths)
        usage(`${file}: no paths`);
    const ajv = new Ajv2020({
        allErrors: true,
        strict: true,         // unknown keywords in a schema are errors
        strictTypes: false,   // if/then and allOf fragments carry no type
        strictTuples: false,  // Point: prefixItems bounded by min/maxItems
        strictRequired: false, // required names declared on the parent
        allowUnionTypes: true, // type: [number, 'null']
    });
    addFormats(ajv);
    // Keywords Ajv must take as annotations: the extensions, OpenAPI's own
    // schema keywords, and the document's top-level members (Ajv checks the
    // resource root when it resolves a reference into it).
    const vocab = new Set([...extensionKeys(spec), 'example', 'externalDocs',
                           'xml', 'discriminator', ...Object.keys(spec)]);
    ajv.addVocabulary([...vocab].filter((k) => !ajv.getKeyword(k)));
    const problems = checkReqIds(spec);
    const schemas = (spec.components && spec.components.schemas) || {};
    for (const [name, s] of Object.entries(schemas))
        if (!ajv.validateSchema(s))
            problems.push(`#/components/schemas/${name}: ` +
                          ajv.errorsText(ajv.errors));
    // The whole document is one schema resource, so that every
    // '#/components/schemas/...' reference resolves inside it.
    ajv.addSchema(spec, SPEC_ID, undefined, false);
    if (problems.length) {
        for (const p of problems)
            console.error(`validate-responses: spec: ${p}`);
        process.exit(2);
    }
    return { spec, ajv, validators: new Map() };
}

// The compiled validator of the schema at ptr (a '#/...' spec pointer).
function validatorAt(ctx, ptr) {
    let v = ctx.validators.get(ptr);
    if (!v) {
        const frag = ptr.slice(1).split('/').map(
            (t) => encodeURIComponent(unescapeToken(decodeURIComponent(t))).replace(/~/g, '~0')
                .replace(/%2F/gi, '~1')).join('/');
        v = ctx.ajv.compile({ $ref: `${SPEC_ID}#${frag}` });
        ctx.validators.set(ptr, v);
    }
    return v;
}

function formatErrors(errors) {
    const out = errors.slice(0, MAX_ERRORS).map((e) => {
        let m = `${e.instancePath || '/'} ${e.message}`;
        if (e.keyword === 'additionalProperties')
            m += ` (${e.params.additionalProperty})`;
        else if (e.keyword === 'enum' || e.keyword === 'const')
            m += ` (${JSON.stringify(e.params.allowedValues ?? e.params.allowedValue)})`;
        return `${m} [${e.schemaPath}]`;
    });
    if (errors.length > MAX_ERRORS)
        out.push(`(+${errors.length - MAX_ERRORS} more)`);
    return out.join('; ');
}

// The operations of the spec, as "METHOD /path", plus the x-unrouted
// cases, as "(unknown-path)" and "(other-method)".
function operations(spec) {
    const ops = [];
    for (const [route, item] of Object.entries(spec.paths))
        for (const m of METHODS)
            if (item && item[m])
                ops.push(`${m.toUpperCase()} ${route}`);
    for (const k of Object.keys(spec['x-unrouted-responses'] || {}))
        if (k !== 'description')
            ops.push(`(${k})`);
    return ops;
}

// --------------------------------------------------------- the records

function listRecords(dir) {
    const files = [];
    const walk = (d) => {
        for (const e of fs.readdirSync(d, { withFileTypes: true })) {
            const p = path.join(d, e.name);
            if (e.isDirectory())
                walk(p);
            else if (e.name.endsWith('.json'))
                files.push(p);
        }
    };
    walk(dir);
    return files.sort();
}

function mediaKey(ct) {
    return String(ct).split(';')[0].trim().toLowerCase();
}

function isJsonMedia(mt) {
    return mt === 'application/json' || mt.endsWith('+json');
}

// The documented response for the status: exact, NXX, then default.
function pickResponse(responses, status) {
    const s = String(status);
    for (const k of [s, `${s[0]}XX`, `${s[0]}xx`, 'default'])
        if (Object.hasOwn(responses, k))
            return k;
    return null;
}

// A header value as the type its schema declares.
function coerceHeader(value, schema) {
    const t = schema && schema.type;
    if ((t === 'integer' || t === 'number') && /^-?[0-9]+(\.[0-9]+)?$/.test(value))
        return Number(value);
    if (t === 'boolean' && (value === 'true' || value === 'false'))
        return value === 'true';
    return value;
}

// Checks one record; returns {key, errors}: key is the operation it
// exercises ("POST /v1/jobs", "(other-method)") or null.
function checkRecord(ctx, rec) {
    const { spec } = ctx;
    const errors = [];
    if (!rec || typeof rec !== 'object' || Array.isArray(rec))
        return { key: null, errors: ['not a JSON object'] };
    if (typeof rec.method !== 'string' || !/^[A-Za-z]+$/.test(rec.method))
        errors.push('"method" is not a method name');
    if (!Number.isInteger(rec.status) || rec.status < 100 || rec.status > 599)
        errors.push('"status" is not an HTTP status');
    if (rec.route !== null && typeof rec.route !== 'string')
        errors.push('"route" is neither a path template nor null');
    if (rec.headers !== undefined && (rec.headers === null ||
            typeof rec.headers !== 'object' || Array.isArray(rec.headers)))
        errors.push('"headers" is not an object');
    if (errors.length)
        return { key: null, errors };
    const method = rec.method.toLowerCase();
    const headers = {};
    for (const [k, v] of Object.entries(rec.headers || {}))
        headers[k.toLowerCase()] = Array.isArray(v) ? v.join(', ') : String(v);

    // the responses map that applies
    let key, responses, respPtr;
    const unrouted = spec['x-unrouted-responses'] || {};
    const item = rec.route === null ? undefined : spec.paths[rec.route];
    if (rec.route === null || item === undefined) {
        if (rec.route !== null)
            return { key: null, errors: [`route ${rec.route} is not in the spec`] };
        if (!unrouted['unknown-path'])
            return { key: null, errors: ['no x-unrouted-responses/unknown-path'] };
        key = '(unknown-path)';
        responses = unrouted['unknown-path'];
        respPtr = '#/x-unrouted-responses/unknown-path';
    } else if (item[method]) {
        key = `${method.toUpperCase()} ${rec.route}`;
        responses = item[method].responses || {};
        respPtr = `#/paths/${escapeToken(rec.route)}/${method}/responses`;
    } else {
        if (!unrouted['other-method'])
            return { key: null, errors: [`${rec.route} has no ${rec.method}`] };
        key = '(other-method)';
        responses = unrouted['other-method'];
        respPtr = '#/x-unrouted-responses/other-method';
        const listed = METHODS.filter((m) => item[m]).map((m) => m.toUpperCase());
        const allow = (headers.allow || '').split(',').map((s) => s.trim())
            .filter((s) => s).sort();
        if (headers.allow !== undefined &&
                allow.join(',') !== [...listed].sort().join(','))
            errors.push(`Allow "${headers.allow}" is not the listed methods ` +
                        `${listed.join(', ')}`);
    }

    const code = pickResponse(responses, rec.status);
    if (code === null)
        return { key, errors: [...errors, `status ${rec.status} is not ` +
            `documented (documented: ${Object.keys(responses).join(', ')})`] };
    const { obj: resp, ptr: rptr } =
        follow(spec, responses[code], `${respPtr}/${escapeToken(code)}`);

    // content type and body
    const content = resp.content || {};
    const hasBody = rec.body !== undefined && rec.body !== null && rec.body !== '';
    const ct = rec.content_type;
    if (Object.keys(content).length === 0) {
        if (hasBody || (ct !== undefined && ct !== null && ct !== ''))
            errors.push(`a body (${ct}) where the spec documents none`);
    } else if (typeof ct !== 'string' || ct === '') {
        errors.push(`no content type (documented: ${Object.keys(content).join(', ')})`);
    } else {
        const want = mediaKey(ct);
        const keys = Object.keys(content);
        const mk = keys.find((k) => mediaKey(k) === want) ||
            keys.find((k) => mediaKey(k) === `${want.split('/')[0]}/*`) ||
            keys.find((k) => mediaKey(k) === '*/*');
        if (!mk) {
            errors.push(`content type ${want} is not documented ` +
                        `(documented: ${keys.join(', ')})`);
        } else {
            const mptr = `${rptr}/content/${escapeToken(mk)}`;
            const media = content[mk];
            if (media && media.schema) {
                const v = validatorAt(ctx, `${mptr}/schema`);
                if (!v(rec.body === undefined ? null : rec.body))
                    errors.push(`body: ${formatErrors(v.errors)}`);
            }
            if (isJsonMedia(want) && want.endsWith('problem+json') &&
                    rec.body && typeof rec.body === 'object') {
                if (rec.body.status !== undefined && rec.body.status !== rec.status)
                    errors.push(`problem status ${rec.body.status} is not ` +
                                `the HTTP status ${rec.status}`);
                if (rec.body.request_id !== undefined &&
                        headers['x-request-id'] !== undefined &&
                        rec.body.request_id !== headers['x-request-id'])
                    errors.push(`problem request_id ${rec.body.request_id} ` +
                                `is not X-Request-Id ${headers['x-request-id']}`);
            }
        }
    }

    // headers
    for (const [name, h0] of Object.entries(resp.headers || {})) {
        if (name.toLowerCase() === 'content-type')
            continue;
        const { obj: h, ptr: hptr } =
            follow(spec, h0, `${rptr}/headers/${escapeToken(name)}`);
        const value = headers[name.toLowerCase()];
        if (value === undefined) {
            if (h.required)
                errors.push(`missing header ${name}`);
            continue;
        }
        if (h.schema) {
            const { obj: hs } = follow(spec, h.schema, `${hptr}/schema`);
            const v = validatorAt(ctx, `${hptr}/schema`);
            if (!v(coerceHeader(value, hs)))
                errors.push(`header ${name} "${value}": ${formatErrors(v.errors)}`);
        }
    }
    return { key, errors };
}

// ---------------------------------------------------------------- main

function main() {
    const opt = parseArgs(process.argv.slice(2));
    const ctx = loadSpec(opt.spec);
    let files = [];
    try {
        files = listRecords(opt.dir);
    } catch (e) {
        console.log(`FAIL ${opt.dir}: cannot read the directory: ${e.message}`);
    }
    let passed = 0;
    let failed = 0;
    const exercised = new Set();
    for (const f of files) {
        let rec;
        let res;
        try {
            rec = JSON.parse(fs.readFileSync(f, 'utf8'));
            res = checkRecord(ctx, rec);
        } catch (e) {
            res = { key: null, errors: [e.message] };
        }
        if (res.key)
            exercised.add(res.key);
        if (res.errors.length === 0) {
            passed++;
            continue;
        }
        failed++;
        const what = rec && typeof rec === 'object'
            ? `${rec.method} ${rec.route === null ? '(unlisted path)' : rec.route} ${rec.status}`
            : '(unreadable record)';
        console.log(`FAIL ${f}: ${what}: ${res.errors.join(' | ')}`);
    }
    console.log(`validate-responses: ${files.length} records, ${passed} passed, ` +
                `${failed} failed`);
    let checksPassed = passed;
    let checksFailed = failed;
    if (files.length === 0) {
        console.log(`FAIL ${opt.dir}: no records (*.json)`);
        checksFailed++;
    }
    const ops = operations(ctx.spec);
    const missed = ops.filter((o) => !exercised.has(o));
    console.log(`coverage: ${ops.length - missed.length} of ${ops.length} ` +
                `operations exercised` + (missed.length ? '' : '.'));
    if (missed.length && opt.coverage) {
        for (const o of missed)
            console.log(`FAIL coverage: not exercised: ${o}`);
        checksFailed++;
    } else if (missed.length) {
        console.log(`coverage: not exercised: ${missed.join(', ')}`);
    } else if (opt.coverage) {
        checksPassed++;
    }
    console.log(`${checksPassed} passed, ${checksFailed} failed`);
    process.exit(checksFailed ? 1 : 0);
}

main();

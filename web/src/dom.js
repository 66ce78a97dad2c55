// dom.js - small DOM helpers of the dashboard: building elements, tables
// from rows, file downloads, and placing the field errors of a problem
// document next to the field they name (the element whose data-pointer is
// the longest prefix of the error's JSON pointer).

export function $(sel, root = document) {
    return root.querySelector(sel);
}

// el('button', {type: 'button', onclick: f}, 'text', child...)
export function el(tag, attrs = {}, ...children) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
        if (v === undefined || v === null || v === false)
            continue;
        if (k.startsWith('on') && typeof v === 'function')
            e.addEventListener(k.slice(2), v);
        else if (k === 'dataset')
            Object.assign(e.dataset, v);
        else if (k in e && typeof v !== 'string')
            e[k] = v;
        else
            e.setAttribute(k, v === true ? '' : String(v));
    }
    for (const c of children.flat())
        if (c !== null && c !== undefined && c !== false)
            e.append(c instanceof Node ? c : String(c));
    return e;
}

export function num(v, digits = 4) {
    if (v === null || v === undefined)
        return '–';
    if (typeof v !== 'number')
        return String(v);
    if (Number.isInteger(v))
        return String(v);
    const a = Math.abs(v);
    return a !== 0 && (a < 1e-3 || a >= 1e5) ? v.toExponential(digits - 1) : v.toPrecision(digits);
}

// Fills table with a header row of columns [{key, label}] and one row per
// item of rows ({key: value}); keeps the caption.
export function fillTable(table, columns, rows, rowAttrs) {
    const caption = table.querySelector('caption');
    table.replaceChildren();
    if (caption)
        table.append(caption);
    table.append(el('thead', {}, el('tr', {}, columns.map((c) =>
        el('th', { scope: 'col' }, c.header || c.label)))));
    table.append(el('tbody', {}, rows.map((r, i) => el('tr', rowAttrs ? rowAttrs(r, i) : {},
        columns.map((c, j) => el(j === 0 ? 'th' : 'td', j === 0 ? { scope: 'row' } : {},
            c.render ? c.render(r) : num(r[c.key])))))));
}

export function download(name, text, type) {
    const url = URL.createObjectURL(new Blob([text], { type }));
    const a = el('a', { href: url, download: name });
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
}

export function clearErrors(root = document) {
    for (const e of root.querySelectorAll('.field-error')) {
        e.textContent = '';
    }
    for (const e of root.querySelectorAll('[aria-invalid="true"]'))
        e.removeAttribute('aria-invalid');
}

// Places each {pointer, message} at its field: the element with the
// longest data-pointer prefix of pointer (mapped first by rewrite), its
// .field-error child (or the [data-error-for] element of that pointer)
// gets the message and its inputs aria-invalid. Returns the messages no
// field took, for a general error line.
export function placeErrors(errors, rewrite = (p) => p) {
    const left = [];
    for (const { pointer, message } of errors) {
        let p = rewrite(pointer || '');
        let target = null;
        while (p !== null) {
            target = document.querySelector(`[data-pointer="${CSS.escape(p)}"]`);
            if (target)
                break;
            p = p === '' ? null : p.slice(0, Math.max(0, p.lastIndexOf('/')));
        }
        const slot = target && (target.querySelector(':scope > .field-error') ||
            document.querySelector(`[data-error-for="${CSS.escape(p)}"]`));
        if (!slot) {
            left.push(`${pointer}: ${message}`);
            continue;
        }
        slot.textContent = slot.textContent ? `${slot.textContent}; ${message}` : message;
        const inputs = target.matches('input, select, textarea') ? [target]
            : target.querySelectorAll('input, select, textarea');
        for (const i of inputs)
            i.setAttribute('aria-invalid', 'true');
    }
    return left;
}

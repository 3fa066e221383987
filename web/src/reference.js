// The builtin reference beside the editor, read from what the module itself
// prints for `gfxlab --list-builtins --markdown` (the builtin tables), so it
// always matches the interpreter that runs the scripts.

// Markdown lines "- `sig` — doc" under "## Section", and constants lines
// "Label: `A`, `B`" under "### Constants".
export function parseReference(md) {
    const entries = [];
    let section = '', constants = false;
    for (const line of md.split('\n')) {
        let m;
        if ((m = /^## (.*)/.exec(line))) {
            section = m[1].trim();
            constants = false;
        } else if (/^### Constants/.test(line)) {
            constants = true;
        } else if ((m = /^- `([^`]+)`\s*(?:—|-)?\s*(.*)$/.exec(line))) {
            const sig = m[1];
            const name = (/^[A-Za-z_]\w*/.exec(sig) || [sig])[0];
            entries.push({name, sig, doc: m[2].trim(), section, constant: false});
        } else if (constants && (m = /^([^:`]+):\s*(`.*)$/.exec(line))) {
            for (const c of m[2].matchAll(/`([^`]+)`/g)) {
                entries.push({name: c[1], sig: c[1], doc: `${m[1].trim()} (${section})`,
                              section: m[1].trim(), constant: true});
            }
        }
    }
    return entries;
}

export class ReferencePanel {
    constructor({input, list, count, onPick}) {
        this.input = input;
        this.list = list;
        this.count = count;
        this.onPick = onPick;
        this.entries = [];
        input.addEventListener('input', () => this.render());
    }

    set(entries) {
        this.entries = entries;
        this.render();
    }

    search(word) {
        this.input.value = word;
        this.render();
        this.input.focus();
    }

    // Names that start with the query first, then names containing it,
    // then entries whose text mentions every word of it.
    matches(q) {
        q = q.trim().toLowerCase();
        if (!q) {
            return this.entries;
        }
        const words = q.split(/\s+/);
        const scored = [];
        for (const e of this.entries) {
            const n = e.name.toLowerCase();
            const text = (e.sig + ' ' + e.doc + ' ' + e.section).toLowerCase();
            let s = n === q ? 0 : n.startsWith(q) ? 1 : n.includes(q) ? 2 : -1;
            if (s < 0 && words.every((w) => text.includes(w))) {
                s = 3;
            }
            if (s >= 0) {
                scored.push([s, e]);
            }
        }
        scored.sort((a, b) => a[0] - b[0]);
        return scored.map((x) => x[1]);
    }

    render() {
        const found = this.matches(this.input.value);
        this.count.textContent = `${found.length} of ${this.entries.length}`;
        const frag = document.createDocumentFragment();
        let section = null;
        const grouped = !this.input.value.trim();
        for (const e of found.slice(0, 400)) {
            if (grouped && e.section !== section && !e.constant) {
                section = e.section;
                const h = document.createElement('h3');
                h.textContent = section;
                frag.append(h);
            }
            const item = document.createElement('div');
            item.className = 'ref-entry';
            item.dataset.name = e.name;
            const sig = document.createElement('code');
            sig.textContent = e.sig;
            const doc = document.createElement('p');
            doc.textContent = e.doc;
            item.append(sig, doc);
            item.title = 'Click to insert ' + e.name;
            item.addEventListener('click', () => this.onPick(e));
            frag.append(item);
        }
        this.list.replaceChildren(frag);
    }
}

// The editor: CodeMirror 6 with gfxlab's syntax, line numbers, bracket
// matching, completion and hover help from the builtin reference, and the
// run's diagnostics marked on their lines.
import {EditorState, Compartment, StateField, StateEffect, Prec} from '@codemirror/state';
import {EditorView, keymap, lineNumbers, highlightActiveLine, highlightActiveLineGutter,
        highlightSpecialChars, drawSelection, dropCursor, rectangularSelection,
        crosshairCursor, Decoration, hoverTooltip} from '@codemirror/view';
import {indentOnInput, bracketMatching, syntaxHighlighting, indentUnit} from '@codemirror/language';
import {defaultKeymap, history, historyKeymap, indentWithTab} from '@codemirror/commands';
import {searchKeymap, highlightSelectionMatches} from '@codemirror/search';
import {autocompletion, closeBrackets, closeBracketsKeymap, completionKeymap} from '@codemirror/autocomplete';
import {lintGutter, setDiagnostics, lintKeymap} from '@codemirror/lint';
import {gfxlabLanguage, gfxlabHighlight} from './lang.js';

// {====== Diagnostic lines ======}

const setMarks = StateEffect.define();

// Whole-line marks for the lines with errors (and warnings).
const markField = StateField.define({
    create: () => Decoration.none,
    update(marks, tr) {
        marks = marks.map(tr.changes);
        for (const e of tr.effects) {
            if (e.is(setMarks)) {
                marks = Decoration.set(e.value.map((d) => Decoration.line({
                    attributes: {class: d.severity === 'error' ? 'cm-error-line' : 'cm-warning-line',
                                 'data-diag-line': String(d.line)},
                }).range(d.from)), true);
            }
        }
        return marks;
    },
    provide: (f) => EditorView.decorations.from(f),
});

// Byte column (1-based, as the lexer counts) to a character offset in text.
function byteColumnToIndex(text, col) {
    const enc = new TextEncoder();
    let bytes = 0, i = 0;
    while (i < text.length && bytes < col - 1) {
        const cp = text.codePointAt(i);
        const n = cp > 0xffff ? 2 : 1;
        bytes += enc.encode(String.fromCodePoint(cp)).length;
        i += n;
    }
    return i;
}

export class Editor {
    constructor(parent, {text, onChange, onRun, onHelp}) {
        this.names = {builtins: new Set(), constants: new Set()};
        this.reference = new Map(); // name -> entry
        this.language = new Compartment();
        this.onHelp = onHelp;
        const runKeys = Prec.highest(keymap.of([
            {key: 'Mod-Enter', run: () => { onRun(); return true; }},
            {key: 'Shift-Enter', run: () => { onRun(); return true; }},
            {key: 'F1', run: (v) => { this.helpAtCursor(v); return true; }},
        ]));
        this.view = new EditorView({
            parent,
            state: EditorState.create({
                doc: text,
                extensions: [
                    runKeys,
                    lineNumbers(), highlightActiveLineGutter(), highlightSpecialChars(),
                    history(), drawSelection(), dropCursor(),
                    EditorState.allowMultipleSelections.of(true), indentOnInput(),
                    indentUnit.of('  '),
                    this.language.of(gfxlabLanguage(this.names)),
                    syntaxHighlighting(gfxlabHighlight), bracketMatching(), closeBrackets(),
                    autocompletion({override: [(cx) => this.complete(cx)]}),
                    rectangularSelection(), crosshairCursor(), highlightActiveLine(),
                    highlightSelectionMatches(), lintGutter(), markField,
                    hoverTooltip((view, pos) => this.hover(view, pos)),
                    keymap.of([...closeBracketsKeymap, ...defaultKeymap, ...searchKeymap,
                               ...historyKeymap, ...completionKeymap, ...lintKeymap,
                               indentWithTab]),
                    EditorView.updateListener.of((u) => {
                        if (u.docChanged) {
                            onChange(u.state.doc.toString());
                        }
                    }),
                    EditorView.contentAttributes.of({'aria-label': 'gfxlab script'}),
                ],
            }),
        });
    }

    get text() {
        return this.view.state.doc.toString();
    }

    set text(s) {
        this.view.dispatch({changes: {from: 0, to: this.view.state.doc.length, insert: s},
                            selection: {anchor: 0}, scrollIntoView: true});
    }

    focus() {
        this.view.focus();
    }

    // The builtin reference: entries {name, sig, doc, section, constant}.
    setReference(entries) {
        this.reference = new Map();
        this.names.builtins.clear();
        this.names.constants.clear();
        for (const e of entries) {
            this.reference.set(e.name, e);
            (e.constant ? this.names.constants : this.names.builtins).add(e.name);
        }
        this.view.dispatch({effects: this.language.reconfigure(gfxlabLanguage(this.names))});
    }

    wordAt(state, pos) {
        const line = state.doc.lineAt(pos);
        const s = line.text;
        let a = pos - line.from, b = a;
        while (a > 0 && /\w/.test(s[a - 1])) {
            a--;
        }
        while (b < s.length && /\w/.test(s[b])) {
            b++;
        }
        return a < b ? {from: line.from + a, to: line.from + b, word: s.slice(a, b)} : null;
    }

    complete(cx) {
        const w = cx.matchBefore(/\w+/);
        if (!w || (w.from === w.to && !cx.explicit)) {
            return null;
        }
        const options = [];
        for (const e of this.reference.values()) {
            options.push({label: e.name, type: e.constant ? 'constant' : 'function',
                          detail: e.constant ? e.section : e.sig.slice(e.name.length),
                          info: e.doc});
        }
        for (const k of ['let', 'fn', 'if', 'else', 'while', 'for', 'in', 'step', 'break',
                         'continue', 'return', 'with', 'true', 'false', 'nil']) {
            options.push({label: k, type: 'keyword'});
        }
        return {from: w.from, options, validFor: /^\w*$/};
    }

    hover(view, pos) {
        const w = this.wordAt(view.state, pos);
        const e = w && this.reference.get(w.word);
        if (!e) {
            return null;
        }
        return {
            pos: w.from, end: w.to, above: true,
            create() {
                const dom = document.createElement('div');
                dom.className = 'cm-gfx-hover';
                const sig = document.createElement('code');
                sig.textContent = e.constant ? `${e.name}  (${e.section})` : e.sig;
                dom.append(sig);
                if (e.doc) {
                    const p = document.createElement('div');
                    p.textContent = e.doc;
                    dom.append(p);
                }
                return {dom};
            },
        };
    }

    helpAtCursor(view) {
        const w = this.wordAt(view.state, view.state.selection.main.head);
        if (w && this.onHelp) {
            this.onHelp(w.word);
        }
    }

    // Mark diagnostics: [{line, col, len, severity, message}] (byte columns).
    setDiagnostics(list) {
        const doc = this.view.state.doc;
        const diags = [], marks = [];
        for (const d of list) {
            if (!(d.line >= 1 && d.line <= doc.lines)) {
                continue;
            }
            const line = doc.line(d.line);
            const from = line.from + Math.min(byteColumnToIndex(line.text, d.col || 1), line.length);
            const to = Math.min(line.to, from + Math.max(1, d.len || 1));
            diags.push({from, to: Math.max(to, from), severity: d.severity, message: d.message});
            marks.push({from: line.from, line: d.line, severity: d.severity});
        }
        marks.sort((a, b) => a.from - b.from);
        const uniq = marks.filter((m, i) => i === 0 || m.from !== marks[i - 1].from);
        this.view.dispatch(setDiagnostics(this.view.state, diags));
        this.view.dispatch({effects: setMarks.of(uniq)});
    }

    // Put the cursor at a line and byte column and show it.
    jumpTo(lineNo, col) {
        const doc = this.view.state.doc;
        const line = doc.line(Math.max(1, Math.min(lineNo, doc.lines)));
        const pos = line.from + Math.min(byteColumnToIndex(line.text, col || 1), line.length);
        this.view.dispatch({selection: {anchor: pos}, scrollIntoView: true});
        this.view.focus();
    }

    // Replace every occurrence of the string literal "from" with "to".
    replaceString(from, to) {
        const text = this.text, needle = JSON.stringify(from);
        const changes = [];
        for (let i = text.indexOf(needle); i >= 0; i = text.indexOf(needle, i + 1)) {
            changes.push({from: i, to: i + needle.length, insert: JSON.stringify(to)});
        }
        if (changes.length) {
            this.view.dispatch({changes});
        }
        return changes.length;
    }

    insert(text) {
        const r = this.view.state.selection.main;
        this.view.dispatch({changes: {from: r.from, to: r.to, insert: text},
                            selection: {anchor: r.from + text.length}, scrollIntoView: true});
        this.view.focus();
    }
}

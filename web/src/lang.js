// gfxlab's syntax for the editor: a stream tokenizer with the lexer's
// tokens (grammar/lexer.l) — keywords, C type words, numbers, #colours,
// strings, comments — and the builtin and constant names of the reference,
// plus indentation by bracket depth.
import {StreamLanguage, HighlightStyle} from '@codemirror/language';
import {tags as t} from '@lezer/highlight';

const KEYWORDS = new Set(['let', 'fn', 'if', 'else', 'while', 'for', 'in', 'step', 'break',
                          'continue', 'return', 'with', 'and', 'or', 'not']);
const ATOMS = new Set(['true', 'false', 'nil']);
const CTYPES = new Set(['int', 'float', 'double', 'long', 'short', 'unsigned', 'char', 'var']);
const OPEN = '([{', CLOSE = ')]}';

// names: {builtins: Set, constants: Set}, filled in when the reference arrives.
export function gfxlabLanguage(names) {
    return StreamLanguage.define({
        name: 'gfxlab',
        startState: () => ({comment: false, depth: 0, after: null}),
        copyState: (s) => ({...s}),
        token(stream, s) {
            if (s.comment) {
                return blockComment(stream, s);
            }
            if (stream.eatSpace()) {
                return null;
            }
            if (stream.match('//')) {
                stream.skipToEnd();
                return 'comment';
            }
            if (stream.match('/*')) {
                s.comment = true;
                return blockComment(stream, s);
            }
            const ch = stream.peek();
            if (ch === '"') {
                return string(stream);
            }
            if (stream.match(/^#[0-9a-fA-F]+/)) {
                return 'color';
            }
            if (stream.match(/^0[xX][0-9a-fA-F]+/) ||
                stream.match(/^(\d+(\.\d+)?|\.\d+)([eE][+-]?\d+)?/)) {
                return 'number';
            }
            if (stream.match(/^[A-Za-z_]\w*/)) {
                return word(stream, s, names);
            }
            stream.next();
            if (OPEN.includes(ch)) {
                s.depth++;
                return 'bracket';
            }
            if (CLOSE.includes(ch)) {
                s.depth = Math.max(0, s.depth - 1);
                return 'bracket';
            }
            return '+-*/%<>=!&|.:'.includes(ch) ? 'operator' : 'punctuation';
        },
        indent(s, textAfter, cx) {
            const closing = textAfter && CLOSE.includes(textAfter[0]) ? 1 : 0;
            return Math.max(0, s.depth - closing) * cx.unit;
        },
        languageData: {
            commentTokens: {line: '//', block: {open: '/*', close: '*/'}},
            closeBrackets: {brackets: ['(', '[', '{', '"']},
            indentOnInput: /^\s*[)\]}]$/,
        },
        tokenTable: {color: t.color},
    });
}

function blockComment(stream, s) {
    if (stream.skipTo('*/')) {
        stream.match('*/');
        s.comment = false;
    } else {
        stream.skipToEnd();
    }
    return 'comment';
}

function string(stream) {
    stream.next();
    let escaped = false, ch;
    while ((ch = stream.next()) != null) {
        if (ch === '"' && !escaped) {
            return 'string';
        }
        escaped = !escaped && ch === '\\';
    }
    return 'string';
}

function word(stream, s, names) {
    const w = stream.current();
    const after = s.after;
    s.after = null;
    if (KEYWORDS.has(w)) {
        s.after = w === 'fn' || w === 'let' ? w : null;
        return 'keyword';
    }
    if (ATOMS.has(w)) {
        return 'atom';
    }
    if (CTYPES.has(w) && !stream.match(/^\s*\(/, false)) {
        return 'typeName';
    }
    if (after) {
        return after === 'fn' ? 'variableName.function.definition' : 'variableName.definition';
    }
    if (names.constants.has(w)) {
        return 'variableName.constant';
    }
    if (names.builtins.has(w)) {
        return 'variableName.standard';
    }
    return 'variableName';
}

// Colours in the spirit of a printed listing: quiet names, clear literals.
export const gfxlabHighlight = HighlightStyle.define([
    {tag: t.keyword, color: '#7a1fa2', fontWeight: '600'},
    {tag: t.atom, color: '#9c27b0'},
    {tag: t.typeName, color: '#0d7a6f'},
    {tag: t.number, color: '#b45309'},
    {tag: t.color, color: '#b45309', textDecoration: 'underline dotted'},
    {tag: t.string, color: '#15803d'},
    {tag: t.comment, color: '#6b7280', fontStyle: 'italic'},
    {tag: t.standard(t.variableName), color: '#1d4ed8'},
    {tag: t.constant(t.variableName), color: '#a21caf'},
    {tag: t.definition(t.variableName), color: '#0f172a', fontWeight: '600'},
    {tag: t.definition(t.function(t.variableName)), color: '#0f172a', fontWeight: '600'},
    {tag: t.operator, color: '#475569'},
    {tag: t.bracket, color: '#475569'},
]);

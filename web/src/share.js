// A script in the page's address: #name=FILE&z=DATA, DATA being the
// script's UTF-8 deflated and in base64url. The fragment never leaves the
// browser (it is not sent to the server), so sharing sends nothing anywhere.
// The scripts are also kept in local storage, one per file name.

function toBase64Url(bytes) {
    let s = '';
    for (let i = 0; i < bytes.length; i += 0x8000) {
        s += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
    }
    return btoa(s).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(s) {
    const b = atob(s.replace(/-/g, '+').replace(/_/g, '/'));
    return Uint8Array.from(b, (c) => c.charCodeAt(0));
}

async function pipe(bytes, stream) {
    const out = new Blob([bytes]).stream().pipeThrough(stream);
    return new Uint8Array(await new Response(out).arrayBuffer());
}

export async function encodeFragment(name, text) {
    const bytes = new TextEncoder().encode(text);
    const p = new URLSearchParams();
    p.set('name', name);
    if (typeof CompressionStream === 'function') {
        p.set('z', toBase64Url(await pipe(bytes, new CompressionStream('deflate-raw'))));
    } else {
        p.set('code', toBase64Url(bytes));
    }
    return '#' + p.toString();
}

// {name, text} from a fragment, or null if it holds no script.
export async function decodeFragment(hash) {
    const p = new URLSearchParams(hash.replace(/^#/, ''));
    try {
        let bytes;
        if (p.has('z')) {
            bytes = await pipe(fromBase64Url(p.get('z')), new DecompressionStream('deflate-raw'));
        } else if (p.has('code')) {
            bytes = fromBase64Url(p.get('code'));
        } else {
            return null;
        }
        return {name: p.get('name') || 'shared.gfx',
                text: new TextDecoder().decode(bytes)};
    } catch (e) {
        return {error: 'the link does not hold a readable script'};
    }
}

const PREFIX = 'gfxlab.playground.';

export const store = {
    get(key) {
        try {
            return localStorage.getItem(PREFIX + key);
        } catch (e) {
            return null; // storage blocked
        }
    },
    set(key, value) {
        try {
            if (value === null) {
                localStorage.removeItem(PREFIX + key);
            } else {
                localStorage.setItem(PREFIX + key, value);
            }
        } catch (e) {
            // full or blocked: the script is still in the editor
        }
    },
};

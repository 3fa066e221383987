# The repository stands alone: no tracked file refers to files that are
# not in it (the design and style documents of the people who built it,
# their notes, machine paths), to how the work was organised (who reviews
# it, issue numbers), and every relative link of the Markdown files leads
# to a file inside the repository. (The patterns below are written with
# brackets so that this file does not match them itself.)
. "$(dirname "$0")/lib.sh"
if git -C "$SRC" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git -C "$SRC" ls-files > files.txt
else
    (cd "$SRC" && find . -type f ! -path './build*' ! -path './out/*' ! -path './.git/*' | sed 's,^\./,,') > files.txt
fi
check '[ "$(wc -l < files.txt)" -gt 100 ]' "listed the repository's files"
patterns='/wor[k]/|/hom[e]/|[.][.]/share[d]|share[d]/(notes|data)|DESIG[N]|STYL[E][.]md|note[s]/[a-z]+[.]md|[Tt]he lea[d]\b|[Ff]or the lea[d]|[Ii]ssu[e] #?[0-9]|issue[s]/[0-9]|anothe[r] helper|othe[r] helpers'
(cd "$SRC" && tr '\n' '\0' < "$OUT/files.txt" | xargs -0 grep -n -I -E "$patterns" 2>/dev/null) > refs.txt
if [ -s refs.txt ]; then
    echo "FAIL: these lines refer to things outside the repository or to how the work was split:"
    cat refs.txt; fails=$((fails+1))
fi
# relative links in Markdown: [text](path) and ![alt](path)
grep '\.md$' files.txt | while read -r md; do
    dir=$(dirname "$md")
    grep -o '\]([^)]*)' "$SRC/$md" | sed 's/^](//; s/)$//; s/#.*//; s/ .*//' | while read -r target; do
        case $target in ""|http:*|https:*|mailto:*) continue ;; esac
        path="$SRC/$dir/$target"
        if [ ! -e "$path" ]; then
            echo "FAIL: $md links to $target, which does not exist"
        else
            real=$(cd "$(dirname "$path")" && pwd -P)
            case $real/ in "$(cd "$SRC" && pwd -P)"/*) ;; *) echo "FAIL: $md links to $target, outside the repository" ;; esac
        fi
    done
done > links.txt
if [ -s links.txt ]; then cat links.txt; fails=$((fails+1)); fi
finish

# numericValues.awk: list every number of a YAML dictionary, with where it is and what it is.
#   awk -f numericValues.awk system/controlDict.yaml
# prints one line per number: LINE<TAB>COLUMN<TAB>LENGTH<TAB>PATH<TAB>VALUE, where PATH is the key
# path as mps::Dictionary names it in its errors (endTime, blowUp.domainMargin, fluid[0].max[1],
# freeSurface.beta, functions.runUp.stations.a.x): block maps and block lists by their indentation,
# flow maps and flow lists written on one line ({criterion: numberDensity, beta: 0.97}, [0.0, 0.0])
# by their brackets. A list item's component index [k] is the last part of PATH. Used by
# checkEveryKeyRange; a number inside a string or a flow collection spread over several lines is
# not listed (the tutorials' dictionaries have neither).

function isNumber(s) {
    return s ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/
}

function joinPath(n,    k, p) {
    p = ""
    for (k = 1; k <= n; ++k) {
        if (substr(label[k], 1, 1) == "[") {
            p = p label[k]
        } else {
            p = (p == "" ? "" : p ".") label[k]
        }
    }
    return p
}

# Pop the block entries at column col or deeper (a list item at col itself stays when keep).
function popTo(col, keepItemAt) {
    while (depth > 0 && (column[depth] > col || (column[depth] == col && !(keepItemAt && substr(label[depth], 1, 1) == "[")))) {
        --depth
    }
}

function emit(col, len, path, value) {
    if (isNumber(value)) {
        printf "%d\t%d\t%d\t%s\t%s\n", NR, col, len, path, value
    }
}

# One flow collection starting at text position pos (1-based) of line, inside the key path base.
function flow(text, pos, base,    n, c, ctxType, ctxKey, ctxIndex, top, p, start, tok, end, q) {
    top = 0
    n = length(text)
    p = pos
    while (p <= n) {
        c = substr(text, p, 1)
        if (c == " ") { ++p; continue }
        if (c == "#") { break }
        if (c == "{" || c == "[") {
            ++top
            ctxType[top] = c
            ctxKey[top] = ""
            ctxIndex[top] = 0
            ++p
            continue
        }
        if (c == "}" || c == "]") { --top; ++p; if (top == 0) break; continue }
        if (c == ",") {
            if (ctxType[top] == "[") { ++ctxIndex[top] } else { ctxKey[top] = "" }
            ++p
            continue
        }
        # a plain scalar: up to , ] } or ": "
        start = p
        while (p <= n) {
            c = substr(text, p, 1)
            if (c == "," || c == "]" || c == "}") break
            if (c == ":" && (p == n || substr(text, p + 1, 1) == " ")) break
            ++p
        }
        tok = substr(text, start, p - start)
        sub(/ +$/, "", tok)
        if (c == ":" && ctxType[top] == "{") {
            ctxKey[top] = tok
            ++p
            continue
        }
        q = base
        for (end = 1; end <= top; ++end) {
            q = q (ctxType[end] == "[" ? "[" ctxIndex[end] "]" : "." ctxKey[end])
        }
        emit(start, length(tok), q, tok)
    }
}

BEGIN { depth = 0 }

{
    line = $0
    if (line ~ /^[[:space:]]*(#.*)?$/) next
    match(line, /^ */)
    col = RLENGTH + 1
    rest = substr(line, col)
    # block list items: "- " (possibly several on one line)
    while (substr(rest, 1, 2) == "- ") {
        popTo(col, 1)
        if (depth > 0 && column[depth] == col && substr(label[depth], 1, 1) == "[") {
            --depth
        }
        parent = joinPath(depth)
        item = items[parent]++
        ++depth
        column[depth] = col
        label[depth] = "[" item "]"
        rest = substr(rest, 3)
        match(rest, /^ */)
        col += 2 + RLENGTH
        rest = substr(rest, RLENGTH + 1)
    }
    if (!match(rest, /^[A-Za-z_][A-Za-z0-9_]*:( |$)/)) {
        # a scalar list item ("- 0.5")
        if (depth > 0 && column[depth] == col - 2) {
            value = rest
            sub(/[[:space:]]+#.*$/, "", value)
            sub(/[[:space:]]+$/, "", value)
            emit(col, length(value), joinPath(depth), value)
        }
        next
    }
    key = substr(rest, 1, index(rest, ":") - 1)
    popTo(col, 1)
    ++depth
    column[depth] = col
    label[depth] = key
    path = joinPath(depth)
    vpos = col + length(key) + 1
    value = substr(line, vpos)
    match(value, /^ */)
    vpos += RLENGTH
    value = substr(value, RLENGTH + 1)
    first = substr(value, 1, 1)
    if (first == "{" || first == "[") {
        flow(line, vpos, path)
    } else if (first != "" && first != "#") {
        sub(/[[:space:]]+#.*$/, "", value)
        sub(/[[:space:]]+$/, "", value)
        emit(vpos, length(value), path, value)
    }
}

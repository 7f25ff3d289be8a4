# dictionaryItems.awk: list every number, or every key, of a YAML dictionary, with where it is.
#   awk -f dictionaryItems.awk system/controlDict.yaml              (numbers)
#   awk -v list=keys -f dictionaryItems.awk system/controlDict.yaml (keys)
# Numbers: one line per number: LINE<TAB>COLUMN<TAB>LENGTH<TAB>PATH<TAB>VALUE, where PATH is the key
# path as mps::Dictionary names it in its errors (endTime, blowUp.domainMargin, fluid[0].max[1],
# freeSurface.beta, functions.runUp.stations.a.x): block maps and block lists by their indentation,
# flow maps and flow lists written on one line ({criterion: numberDensity, beta: 0.97}, [0.0, 0.0])
# by their brackets. A list item's component index [k] is the last part of PATH. Used by
# checkEveryKeyRange; a number inside a string or a flow collection spread over several lines is
# not listed (the tutorials' dictionaries have neither). Quoted scalars are read to their closing
# quote (a study's pattern holds commas and brackets).
# Keys: one line per key, block keys and keys of one-line flow maps alike:
#   LINE<TAB>COLUMN<TAB>KEYLENGTH<TAB>KIND<TAB>SPAN<TAB>ENDLINE<TAB>PATH
# KIND "block": the key starts a line (or follows its "- "), and the key with its value are the
# line's text from COLUMN on and the lines after it up to ENDLINE (a block value's lines, deeper
# than the key). KIND "flow": the key is inside a one-line flow map, and "key: value" is the SPAN
# characters from COLUMN (the separating comma not included). Used by checkEveryKeyMisspelt and
# checkEveryKeyMissing.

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

# A key of a flow map ends at position p (its "," or closing bracket): list it with its value.
function flowKey(text, p, base, top, ctxType, ctxKey, ctxIndex, keyStart,    q, end, span) {
    if (list != "keys" || ctxType[top] != "{" || ctxKey[top] == "") return
    q = base
    for (end = 1; end <= top; ++end) {
        q = q (ctxType[end] == "[" ? "[" ctxIndex[end] "]" : "." ctxKey[end])
    }
    span = substr(text, keyStart[top], p - keyStart[top])
    sub(/ +$/, "", span)
    addKey(NR, keyStart[top], length(ctxKey[top]), "flow", length(span), NR, q)
}

function addKey(ln, col, len, kind, span, endLine, path) {
    ++nKeys
    keyText[nKeys] = ln "\t" col "\t" len "\t" kind "\t" span
    keyEnd[nKeys] = endLine
    keyPath[nKeys] = path
}

# Block keys whose value is on the lines below wait for the first line not inside their value.
function closeBlocks(f, dash) {
    while (nOpen > 0 && (openColumn[nOpen] > f || (openColumn[nOpen] == f && !dash))) {
        keyEnd[openKey[nOpen]] = lastContent
        --nOpen
    }
}

function emit(col, len, path, value) {
    if (list == "keys") return
    if (isNumber(value)) {
        printf "%d\t%d\t%d\t%s\t%s\n", NR, col, len, path, value
    }
}

# One flow collection starting at text position pos (1-based) of line, inside the key path base.
function flow(text, pos, base,    n, c, ctxType, ctxKey, ctxIndex, keyStart, top, p, start, tok, end, q) {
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
        if (c == "}" || c == "]") { flowKey(text, p, base, top, ctxType, ctxKey, ctxIndex, keyStart); --top; ++p; if (top == 0) break; continue }
        if (c == ",") {
            flowKey(text, p, base, top, ctxType, ctxKey, ctxIndex, keyStart)
            if (ctxType[top] == "[") { ++ctxIndex[top] } else { ctxKey[top] = "" }
            ++p
            continue
        }
        # a quoted scalar: to its closing quote ('' inside single quotes, \" inside double)
        start = p
        if (c == "'" || c == "\"") {
            for (++p; p <= n; ++p) {
                if (c == "'" && substr(text, p, 2) == "''") { ++p; continue }
                if (c == "\"" && substr(text, p, 1) == "\\") { ++p; continue }
                if (substr(text, p, 1) == c) { ++p; break }
            }
        }
        # a plain scalar (or what follows the quotes): up to , ] } or ": "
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
            keyStart[top] = start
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

BEGIN { depth = 0; nKeys = 0; nOpen = 0; lastContent = 0 }

END {
    closeBlocks(0, 0)
    for (k = 1; k <= nKeys; ++k) {
        printf "%s\t%d\t%s\n", keyText[k], keyEnd[k], keyPath[k]
    }
}

{
    line = $0
    if (line ~ /^[[:space:]]*(#.*)?$/) next
    match(line, /^ */)
    col = RLENGTH + 1
    rest = substr(line, col)
    closeBlocks(col, substr(rest, 1, 2) == "- " || rest == "-")
    lastContent = NR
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
    # keys may hold dots: a study's parameters name a case key (mpsSchemes.kernel)
    if (!match(rest, /^[A-Za-z_][A-Za-z0-9_.]*:( |$)/)) {
        # a flow collection as a list item ("- {model: constant}")
        first = substr(rest, 1, 1)
        if (depth > 0 && column[depth] == col - 2 && (first == "{" || first == "[")) {
            flow(line, col, joinPath(depth))
            next
        }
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
    if (list == "keys") {
        addKey(NR, col, length(key), "block", 0, NR, path)
        if (first == "" || first == "#") {
            ++nOpen
            openColumn[nOpen] = col
            openKey[nOpen] = nKeys
        }
    }
    if (first == "{" || first == "[") {
        flow(line, vpos, path)
    } else if (first != "" && first != "#") {
        sub(/[[:space:]]+#.*$/, "", value)
        sub(/[[:space:]]+$/, "", value)
        emit(vpos, length(value), path, value)
    }
}

"""Prose with mathematics in it, typeset as a textbook would: every formula in math mode.

The records' prose (assumptions, reasons, notes, check methods) is written in the chapter's Unicode
notation so that it reads well in a terminal: ``σ = E(α − 1) with Young's modulus E > 0``. This
module finds the formulas in such text and sets each one as a single formula, ``$\\sigma = E(\\alpha
- 1)$``, in the symbols' one typeset form from :mod:`morphosym.symbols` (``L0`` is :math:`L_0`,
``t_cr`` is :math:`t_{\\mathrm{cr}}`), for LaTeX (the document) or for Markdown (the notebooks).

How text is told from mathematics:

* a formula is a run of mathematical atoms (a single letter, a Greek letter, a symbol's name such as
  ``S0`` or ``U_b``, a differential ``dS0``, a function such as ``det`` or ``ln`` before its
  argument, a number next to an operator) joined by operators and brackets;
* English words, text punctuation and equation references such as ``(1.50)`` end a formula;
* ``a`` and ``A`` are articles where an English word follows them (``a rod``, ``A definition``);
* in §1.3 the letters that name tensors and vectors there are bold (:data:`TENSORS`);
* a software identifier (``solve_ivp``) is never printed: the text must name the method in words,
  and :func:`prose_latex` refuses any identifier with an underscore that is not mathematics.
"""

from __future__ import annotations

import re
import unicodedata
from dataclasses import dataclass

from ..symbols import LATEX_NAMES

# --- the vocabulary -----------------------------------------------------------------------------

_GREEK = {
    "α": r"\alpha", "β": r"\beta", "γ": r"\gamma", "δ": r"\delta", "ε": r"\varepsilon",
    "ζ": r"\zeta", "η": r"\eta", "θ": r"\theta", "κ": r"\kappa", "λ": r"\lambda", "μ": r"\mu",
    "µ": r"\mu", "ν": r"\nu", "ξ": r"\xi", "π": r"\pi", "ρ": r"\rho", "ϱ": r"\rho", "σ": r"\sigma",
    "τ": r"\tau", "φ": r"\varphi", "χ": r"\chi", "ψ": r"\psi", "ω": r"\omega", "Γ": r"\Gamma",
    "Δ": r"\Delta", "Θ": r"\Theta", "Λ": r"\Lambda", "Σ": r"\Sigma", "Φ": r"\Phi", "Ψ": r"\Psi",
    "Ω": r"\Omega", "Ξ": r"\Xi", "Π": r"\Pi",
    "ℓ": r"\ell", "𝔸": r"\mathbb{A}", "𝔹": r"\mathbb{B}", "𝒢": r"\mathcal{G}", "∞": r"\infty",
}  # fmt: skip
_OPERATORS = {
    "=": "=", "<": "<", ">": ">", ">=": r"\geq", "<=": r"\leq", "≤": r"\leq", "≥": r"\geq",
    "≠": r"\neq", "≈": r"\approx", "≪": r"\ll", "≫": r"\gg", "−": "-", "+": "+", "×": r"\times",
    "·": r"\cdot", "⊗": r"\otimes", "∂": r"\partial", "∇": r"\nabla", "∫": r"\int", "∮": r"\oint",
    "∑": r"\sum", "⇔": r"\Leftrightarrow", "⇒": r"\Rightarrow", "→": r"\to", "|": "|", "~": r"\sim",
    "√": r"\surd", "∛": r"\sqrt[3]{}", "½": r"\tfrac{1}{2}", "/": "/", "∈": r"\in", "±": r"\pm",
}  # fmt: skip
_SUPERSCRIPTS = {"⁰": "0", "¹": "1", "²": "2", "³": "3", "⁴": "4", "⁻": "-", "⁺": "+", "ᵀ": r"\mathsf{T}"}
_SUBSCRIPTS = {"₀": "0", "₁": "1", "₂": "2", "₃": "3", "₄": "4", "ᵢ": "i", "ₐ": "a", "ₜ": "t", "ₙ": "n"}
_SUBSCRIPTS |= {"ₕ": "h", "ᵣ": "r", "₋": "-", "₊": "+", "ⱼ": "j"}
_ACCENTS = {"\u0307": r"\dot", "\u0308": r"\ddot", "\u0304": r"\bar", "\u0302": r"\hat", "\u0303": r"\tilde"}
#: functions set upright before their argument
_FUNCTIONS = {
    "det": r"\det", "tr": r"\operatorname{tr}", "diag": r"\operatorname{diag}", "ln": r"\ln",
    "log": r"\ln", "exp": r"\exp", "sin": r"\sin", "cos": r"\cos", "tan": r"\tan", "sinh": r"\sinh",
    "cosh": r"\cosh", "tanh": r"\tanh", "acos": r"\arccos", "min": r"\min", "max": r"\max",
    "adj": r"\operatorname{adj}", "sym": r"\operatorname{sym}", "skew": r"\operatorname{skew}",
    "sgn": r"\operatorname{sgn}", "div": r"\operatorname{div}", "dev": r"\operatorname{dev}",
}  # fmt: skip
#: upper-case words that are words, not products of symbols
_ACRONYMS = frozenset("BVP ODE PDE PDF IVP RTT LSODA BDF FE CI API CLI SI DOF TOC LaTeX TeX".split())
#: words after ``a``/``A`` that make it a symbol, not an article (``with A and T``)
_LINKS = frozenset(
    "and or to is are in at of by as on from with over the for be has its then when if so but maps "
    "grows equals stays times than gives".split()
)
#: subscripts that are words, set upright
_WORD_SUBSCRIPTS = frozenset({"cr", "dim", "eff", "max", "min", "ref", "Fig"})
#: letters that name tensors (bold) in §1.3, and per record the ones that are scalars there
TENSORS = frozenset("ABCEFGIKLMPRTV")
VECTORS = frozenset("bnqvx")
SCALARS: dict[str, frozenset[str]] = {
    "1.43": frozenset("EKP"),
    "1.45": frozenset("EKP"),
    "1.49a": frozenset("E"),
    "1.51c": frozenset("R"),
    "1.60": frozenset("x"),
}

_SHORT_NAME = re.compile(r"^[A-Za-z]{1,2}\d*(?:_[A-Za-z0-9]+)?$")
_EXCLUDED_NAMES = frozenset({"dt", "dl"})  # the symbols Δt, Δl; in prose dt is a differential
#: the symbols' one typeset form, by their ASCII names (``S0``, ``U_b``, ``t_cr``, ``T11``)
LEXICON: dict[str, str] = {
    symbol.name: tex
    for symbol, tex in LATEX_NAMES.items()
    if _SHORT_NAME.match(symbol.name) and symbol.name not in _EXCLUDED_NAMES and len(symbol.name) > 1
}


#: configurations are calligraphic; Tn, Tv are the products of the tensor T with a vector
_CONFIGURATIONS = {
    "B0": r"\mathcal{B}_0",
    "Br": r"\mathcal{B}_r",
    "Bt": r"\mathcal{B}_t",
    "Tn": r"\mathbf{T}\mathbf{n}",
    "Tv": r"\mathbf{T}\mathbf{v}",
}


class ProseError(ValueError):
    """Text that cannot be typeset: a software identifier or a sign with no LaTeX."""


# --- tokens -------------------------------------------------------------------------------------

_TOKEN = re.compile(
    r"""
    (?P<space>\s+)
  | (?P<number>\d+(?:\.\d+)?(?:e[+-]?\d+\b)?)
  | (?P<word>(?:[A-Za-z][\u0300-\u036f]*)+\d*(?:_(?:[A-Za-z0-9α-ω]+|(?=\{)))?)
  | (?P<greek>[α-ωΓ-Ωµϱℓ𝔸𝔹𝒢∞][\u0300-\u036f]*(?:_[A-Za-zα-ω0-9]+|\d+(?![\d.]))?)
  | (?P<op>>=|<=|[=<>≤≥≠≈≪≫−+×·⊗∂∇∫∮∑⇔⇒→|~√∛½/∈±])
  | (?P<sup>[⁰¹²³⁴⁻⁺ᵀ]+)
  | (?P<sub>[₀₁₂₃₄ᵢₐₜₙₕᵣ₋₊ⱼ]+)
  | (?P<open>[(\[{])
  | (?P<close>[)\]}])
  | (?P<other>.)
    """,
    re.VERBOSE | re.DOTALL,
)


@dataclass
class _Item:
    """A token or a bracket group; ``math`` is 'strong' (a formula), 'weak' (joins one) or ''."""

    kind: str
    text: str
    math: str = ""
    tex: str = ""
    children: list[_Item] | None = None
    close: str = ""


def _tokens(text: str) -> list[_Item]:
    text = text.translate(_DOTTED)  # ṡ as s and a combining dot: a Latin letter with its accent
    return [_Item(m.lastgroup or "other", m.group(0)) for m in _TOKEN.finditer(text)]


def _group(tokens: list[_Item]) -> list[_Item]:
    """Nest bracket groups (unbalanced brackets stay plain text)."""
    stack: list[list[_Item]] = [[]]
    opens: list[_Item] = []
    pairs = {"(": ")", "[": "]", "{": "}"}
    for token in tokens:
        if token.kind == "open":
            opens.append(token)
            stack.append([])
        elif token.kind == "close" and opens and pairs[opens[-1].text] == token.text:
            children = stack.pop()
            opener = opens.pop()
            stack[-1].append(_Item("group", opener.text, children=children, close=token.text))
        else:
            stack[-1].append(token)
    while opens:  # unbalanced: flatten back
        children = stack.pop()
        stack[-1] += [_Item("other", opens.pop().text), *children]
    return stack[0]


# --- classification -----------------------------------------------------------------------------

_REFERENCE = re.compile(r"^(?:[\dT]\.\d+[a-z]?|§\d(?:\.\d)*)(?:(?:, ?| and | or |–|-)(?:[\dT]\.\d+[a-z]?))*$")


@dataclass(frozen=True)
class _Context:
    bold: frozenset[str]
    markdown: bool


#: the precomposed Latin letters with a dot above (ṡ, ṗ), read as the letter and a combining dot
_DOTTED = str.maketrans({c: unicodedata.normalize("NFD", c) for c in "ḃċḋėḟġḣṁṅȯṗṙṡṫẇẋẏż"})


def _subscript(index: str, context: _Context) -> str:
    if any(c in _GREEK for c in index):  # ṡ_rθ: components, Latin and Greek
        return "_{" + "".join(_GREEK.get(c, c) + (" " if c in _GREEK else "") for c in index).strip() + "}"
    tensorial = {"ij", "ii", "rr", "zz", "rz"}  # indices, italic; words (cr, dim) are roman
    if index in _WORD_SUBSCRIPTS or (len(index) > 1 and index.isalpha() and index not in tensorial):
        return rf"_{{\mathrm{{{index}}}}}"
    return f"_{{{index}}}" if len(index) > 1 else f"_{index}"


def _letter(char: str, context: _Context, digits: str = "") -> str:
    """One Latin letter with its accents, bold where it names a tensor in §1.3."""
    base, accents = char[0], char[1:]
    tensor = base in context.bold and not digits  # T11 is a component, I1 an invariant, L0 a length
    tex = rf"\mathbf{{{base}}}" if tensor else base
    for accent in accents:
        tex = rf"{_ACCENTS[accent]}{{{tex}}}"
    return tex


def _word_tex(word: str, context: _Context) -> str | None:
    """The LaTeX of a Latin word that is mathematics, or None for an English word."""
    if word.endswith("_"):  # t_{i−1}: the subscript is the group that follows
        head = _word_tex(word[:-1], context)
        return None if head is None else head + "_"
    if word in _CONFIGURATIONS:
        return _CONFIGURATIONS[word]
    name, _, index = word.partition("_")
    if word in LEXICON and not (set(word[:1]) & context.bold):
        return LEXICON[word]
    letters = re.findall(r"[A-Za-z][\u0300-\u036f]*", re.sub(r"\d+$", "", name))
    digits = re.search(r"\d*$", name).group(0)
    plain = "".join(letters)
    accented = any(len(c) > 1 for c in letters)
    sub = _subscript(index, context) if index else ""
    if len(letters) == 1:
        component = digits or (index if re.fullmatch(r"[ijkl]+", index) else "")  # T_ij: an entry, not bold
        tex = _letter(letters[0], context, component)
        return tex + (_subscript(digits, context) if digits else "") + sub
    if plain in _FUNCTIONS and not digits and not index:
        return None  # decided by what follows
    if re.fullmatch(r"d[A-Za-z]", plain) and plain != "do":  # a differential: dS0, dV_r, dt
        return "d" + letters[1][0] + (_subscript(digits, context) if digits else "") + sub  # dV: a measure
    if accented or (plain.isupper() and 2 <= len(plain) <= 3 and plain not in _ACRONYMS):
        return "".join(_letter(c, context) for c in letters) + (_subscript(digits, context) if digits else "")
    if index:
        raise ProseError(f"a software identifier in prose, {word!r}: name the method in words")
    return None


def _classify(items: list[_Item], context: _Context) -> None:
    """Mark each item as mathematics (strong or weak) or text, in place, and give its LaTeX."""
    for index, item in enumerate(items):
        following = _next(items, index)
        if item.kind == "word":
            tex = _word_tex(item.text, context)
            plain = item.text
            if tex is not None and plain in {"a", "A"} and _is_article(items, index):
                tex = None
            if tex is None and plain in _FUNCTIONS and following is not None:
                if following.kind in {"group", "word", "greek", "number"} or (
                    following.kind == "op" and following.text in "∇∂"
                ):
                    tex = _FUNCTIONS[plain]
            if tex is not None:
                item.math, item.tex = "strong", tex
        elif item.kind == "greek":
            letter, _, index = item.text.partition("_")
            digits = re.search(r"\d+$", letter)
            if digits and not index:  # σ0 is σ₀
                letter, index = letter[: digits.start()], digits.group(0)
            base = _GREEK[letter[0]]
            for accent in letter[1:]:
                base = rf"{_ACCENTS[accent]}{{{base}}}"
            if index and any(c in _GREEK for c in index):  # σ_θθ
                index = "".join(_GREEK.get(c, c) + (" " if c in _GREEK else "") for c in index).strip()
                item.math, item.tex = "strong", base + "_{" + index + "}"
            else:
                item.math, item.tex = "strong", base + (_subscript(index, context) if index else "")
        elif item.kind == "number":
            mantissa, _, exponent = item.text.partition("e")
            if exponent:
                tex = rf"10^{{{int(exponent)}}}" if mantissa == "1" else rf"{mantissa}\times "
                f"10^{{{int(exponent)}}}"
            else:
                tex = item.text
            item.math, item.tex = "weak", tex
        elif item.kind == "op":
            item.math, item.tex = "strong", _OPERATORS[item.text]
        elif item.kind in {"sup", "sub"}:
            table = _SUPERSCRIPTS if item.kind == "sup" else _SUBSCRIPTS
            inner = "".join(table[c] for c in item.text)
            item.math, item.tex = "strong", ("^{" if item.kind == "sup" else "_{") + inner + "}"
        elif item.kind == "group":
            _classify_group(item, context)
        elif item.kind == "other":
            _classify_other(items, index, context)
    for index, item in enumerate(items[:-1]):  # (T A⁻ᵀ)_ij: what follows a sub- or superscript sign is math
        after = items[index + 1]
        script = item.kind == "other" and item.text in "^_" and item.math
        if script and after.kind == "word" and not after.math:
            after.math, after.tex = "strong", after.text
        possessive = item.kind == "other" and item.text in "'’" and not item.math
        if possessive and after.kind == "word" and after.text in {"s", "t", "d"}:  # the chapter's, don't
            after.math, after.tex = "", ""


def _classify_group(item: _Item, context: _Context) -> None:
    children = item.children or []
    if _REFERENCE.match("".join(_flat(children)).strip()):  # an equation reference: (1.50), (1.51b, 1.51c)
        for child in children:
            child.math = ""
        item.math = ""
        return
    _classify(children, context)
    for child in children:  # a comma between formulas inside brackets is part of the formula
        if child.kind == "other" and child.text == "," and not child.math:
            child.math, child.tex = "weak", ","
    textual = [c for c in children if c.kind != "space" and not c.math]
    if item.text == "{":
        item.math = "strong"
    elif not textual and children:
        item.math = "strong" if any(c.math == "strong" for c in children) else "weak"
    else:
        item.math = ""


def _classify_other(items: list[_Item], index: int, context: _Context) -> None:
    item = items[index]
    before = items[index - 1] if index > 0 else None
    after = items[index + 1] if index + 1 < len(items) else None
    glued_before = before is not None and before.kind != "space"
    sign = item.text
    if sign == "*" and glued_before:
        item.math, item.tex = "strong", "^{*}"
    elif sign in "'′" and glued_before and before.math and not (after is not None and after.kind == "word"):
        item.math, item.tex = "strong", "'"
    elif sign in "^_" and after is not None and after.kind != "space":
        item.math, item.tex = "strong", sign
    elif sign == "˙" and glued_before:
        item.math, item.tex = "strong", r"^{\boldsymbol{\cdot}}"
    elif sign == ":" and _spaced_between_math(items, index):
        item.math, item.tex = "strong", ":"
    elif sign == "-" and _spaced_between_math(items, index):
        item.math, item.tex = "strong", "-"
    elif sign == "…":
        item.math, item.tex = "weak", r"\ldots"


def _spaced_between_math(items: list[_Item], index: int) -> bool:
    inside = 0 < index < len(items) - 1
    if not (inside and items[index - 1].kind == "space" and items[index + 1].kind == "space"):
        return False
    left, right = _previous(items, index), _next(items, index)
    return bool(left and right and left.math and right.math)


def _next(items: list[_Item], index: int) -> _Item | None:
    for item in items[index + 1 :]:
        if item.kind != "space":
            return item
    return None


def _previous(items: list[_Item], index: int) -> _Item | None:
    for item in reversed(items[:index]):
        if item.kind != "space":
            return item
    return None


def _is_article(items: list[_Item], index: int) -> bool:
    """``a``/``A`` followed by an English word (not a link word such as 'and') is the article."""
    if index + 1 >= len(items) or items[index + 1].kind != "space":
        return False
    following = _next(items, index)
    if following is None or following.kind != "word":
        return False
    word = following.text
    if word in _LINKS or _word_tex(word, _Context(frozenset(), False)) is not None:
        return False
    if word in _FUNCTIONS:
        return False
    if items[index].text == "A":
        previous = _previous(items, index)
        return previous is None or previous.text in {".", ";", ":"}
    return True


def _flat(items: list[_Item]) -> list[str]:
    out: list[str] = []
    for item in items:
        if item.kind == "group":
            out += [item.text, *_flat(item.children or []), item.close]
        else:
            out.append(item.text)
    return out


# --- rendering ----------------------------------------------------------------------------------

_TEXT_LATEX = {
    "–": "--", "—": "---", "…": r"\ldots{}", "§": r"\S{}", "’": "'", "&": r"\&", "%": r"\%",
    "#": r"\#", "_": r"\_", "$": r"\$", "{": r"\{", "}": r"\}", "^": r"\^{}", "~": r"\~{}",
    "\\": r"\textbackslash{}", "<": r"\textless{}", ">": r"\textgreater{}", "|": r"\textbar{}",
}  # fmt: skip
_TEXT_MARKDOWN = {"*": r"\*", "_": r"\_", "$": r"\$", "\\": "\\\\", "<": "&lt;", ">": "&gt;"}


def _math_tex(items: list[_Item], context: _Context) -> str:
    """The LaTeX of a run of mathematical items (spaces between them kept as separators)."""
    out: list[str] = []
    for index, item in enumerate(items):
        if item.kind == "space":
            out.append(" ")
            continue
        if item.kind == "group":
            inner = _math_tex(item.children or [], context)
            if item.text == "{":
                piece = "{" + inner + "}"
            elif item.text == "(" and out and out[-1] == "^":
                piece = "{" + inner + "}"  # 2^(2/3) is 2^{2/3}
            else:
                piece = rf"{item.text}{inner}{item.close}"
        elif item.kind == "op" and item.text == "∂" and _is_partial_t(items, index):
            piece = r"\partial_"
        elif item.text in "^_" and item.kind == "other":
            piece = item.text
        else:
            piece = item.tex
            if out and out[-1] in {"^", "_"} and item.kind in {"word", "greek"} and len(piece) > 1:
                piece = "{" + piece + "}"  # ∫_0^S0 is \int_0^{S_0}
        if out and re.search(r"\\[A-Za-z]+$", out[-1]) and re.match(r"[A-Za-z0-9]", piece):
            out.append(" ")
        out.append(piece)
    tex = "".join(out)
    tex = re.sub(r"\^\{\*\}\^\{([^{}]*)\}", r"^{*\1}", tex)  # α*² is α^{*2}
    tex = re.sub(r"\^\{\*\}\^(\d)", r"^{*\1}", tex)
    tex = re.sub(r"\^\{([^{}]*)\}\^\{\\mathsf\{T\}\}", r"^{\1\\mathsf{T}}", tex)
    tex = re.sub(r"\^\{-\}\^\{?\\mathsf\{T\}\}?", r"^{-\\mathsf{T}}", tex)
    return re.sub(r" {2,}", " ", tex).strip()


def _is_partial_t(items: list[_Item], index: int) -> bool:
    """``∂t γ`` is the time derivative ∂_t γ (not the ``∂t`` of a quotient ∂s/∂t)."""
    if index + 1 >= len(items) or items[index + 1].text != "t":
        return False
    after = items[index + 2] if index + 2 < len(items) else None
    before = items[index - 1] if index > 0 else None
    return not (before is not None and before.text == "/") and not (after is not None and after.text == "/")


def _text(sign: str, context: _Context) -> str:
    if context.markdown:
        return _TEXT_MARKDOWN.get(sign, sign)
    return _TEXT_LATEX.get(sign, sign)


def _render(items: list[_Item], context: _Context) -> str:
    """Text with each maximal run of mathematics set as one formula."""
    out: list[str] = []
    index = 0
    while index < len(items):
        item = items[index]
        if item.math:
            end = index
            while end + 1 < len(items) and (items[end + 1].math or items[end + 1].kind == "space"):
                end += 1
            while items[end].kind == "space":
                end -= 1
            run = items[index : end + 1]
            if any(i.math == "strong" for i in run) or any(i.kind == "group" and i.math for i in run):
                out.append(f"${_math_tex(run, context)}$")
            else:
                out.append("".join(_plain(i, context) for i in run))
            index = end + 1
            continue
        out.append(_plain(item, context))
        index += 1
    return "".join(out)


def _plain(item: _Item, context: _Context) -> str:
    if item.kind == "group":
        opener = _text(item.text, context)
        closer = _text(item.close, context)
        return opener + _render(item.children or [], context) + closer
    if item.kind == "space":
        return " "
    return "".join(_text(c, context) for c in item.text)


def _prose(text: str, section: str | None, label: str | None, markdown: bool) -> str:
    text = unicodedata.normalize("NFD", text).replace("\u2019", "'").replace("=\u0338", "≠")
    text = re.sub(r"(?<![A-Za-z])'(?=[A-Za-z])", "\x02", text)  # an opening quote
    text = text.replace("i.e.", "\x03").replace("e.g.", "\x04")  # Latin, not the letters i and e
    bold: frozenset[str] = frozenset()
    if section is not None and section.startswith("1.3"):
        bold = (TENSORS | VECTORS) - SCALARS.get(label or "", frozenset())
    context = _Context(bold, markdown)
    items = _group(_tokens(text))
    _classify(items, context)
    out = _render(items, context).replace("\x02", "'" if markdown else "`")
    out = out.replace("\x03", "i.e.").replace("\x04", "e.g.")
    strange = sorted({c for c in out if ord(c) > 127})
    if strange and not markdown:
        raise ProseError(f"no LaTeX for {''.join(strange)!r} in: {text}")
    return out


def prose_latex(text: str, section: str | None = None, label: str | None = None) -> str:
    """Text with formulas for LaTeX: each formula in ``$…$``, the rest escaped.

    Parameters
    ----------
    text : str
        Prose in the chapter's Unicode notation.
    section, label : str, optional
        The record's section and label: in §1.3 tensors and vectors are bold (:data:`TENSORS`).

    Raises
    ------
    ProseError
        For a software identifier (``solve_ivp``) or a sign with no LaTeX.
    """
    return _prose(text, section, label, markdown=False)


def prose_markdown(text: str, section: str | None = None, label: str | None = None) -> str:
    """Text with formulas for Markdown with MathJax (the notebooks): formulas in ``$…$``."""
    out = _prose(text, section, label, markdown=True)
    return out

#!/usr/bin/env python3
"""Checks Qt Linguist .ts files: every entry translated (none unfinished or empty), the same set
of %1..%99 and %n placeholders as its source, an accelerator (&) where the source has one, and no
translation left identical to its English source unless each of its words is kept in every
language (a proper name, an abbreviation in capitals, a symbol, a key name) or is the same word in
that language (German "Start", "Test", "System").

    scripts/check_translations.py translations/airmotor_de.ts translations/airmotor_zh_CN.ts

Exits 1 and lists the offending entries when a check fails. tests/app/test_translations.cpp
checks the placeholders too, as part of ctest.
"""
import re
import sys
import xml.etree.ElementTree as ET

PLACEHOLDER = re.compile(r"%(?:[1-9][0-9]?|n)")
# An accelerator is a '&' before a letter or digit; "&&" is a literal ampersand and "&gt;" an
# entity of rich text.
ACCELERATOR = re.compile(r"(?<!&)&(?!&|[a-z]+;|#[0-9]+;)\w")


# Words every language keeps as they are: proper names, symbols and key names (abbreviations in
# capitals, SIMC or ANFIS, are kept anyway).
KEPT_WORDS = {"air", "motor", "workbench", "levenberg", "marquardt", "trainlm", "ctrl", "shift",
              "max", "px", "dpi", "pdf"}
# Words that are the same in the language (loanwords of the field).
SAME_WORDS = {
    "de": {"start", "training", "signal", "system", "test", "robust", "seed", "hardware", "auto",
           "fit"},
    "zh_CN": set(),
}


def english_word(source, language):
    """The first word that makes an identical translation English, or None."""
    text = PLACEHOLDER.sub(" ", source)
    for word in re.findall(r"[A-Za-z]{3,}", text):
        lower = word.lower()
        if word.isupper() or lower in KEPT_WORDS or lower in SAME_WORDS.get(language, set()):
            continue
        return word
    return None


def placeholders(text):
    return sorted(PLACEHOLDER.findall(text or ""))


def check(path):
    problems = []
    count = 0
    match = re.search(r"_([A-Za-z_]+)\.ts$", path)
    language = match.group(1) if match else ""
    for context in ET.parse(path).getroot().iter("context"):
        name = context.findtext("name")
        for message in context.iter("message"):
            source = message.findtext("source") or ""
            translation = message.find("translation")
            if translation is not None and translation.get("type") in ("vanished", "obsolete"):
                continue
            count += 1
            where = f"{path}: {name}: {source!r}"
            if translation is None or translation.get("type") == "unfinished":
                problems.append(f"{where}: unfinished")
                continue
            forms = [f.text or "" for f in translation.iter("numerusform")]
            if message.get("numerus") != "yes":
                forms = [translation.text or ""]
            for form in forms:
                if not form:
                    problems.append(f"{where}: empty translation")
                elif placeholders(form) != placeholders(source):
                    problems.append(f"{where}: placeholders {placeholders(source)} became "
                                    f"{placeholders(form)} in {form!r}")
                elif bool(ACCELERATOR.search(source)) != bool(ACCELERATOR.search(form)):
                    problems.append(f"{where}: accelerator (&) lost or added in {form!r}")
                elif form == source and english_word(source, language):
                    problems.append(f"{where}: left in English ({english_word(source, language)!r})")
    return count, problems


SELF_TEST = """<?xml version="1.0" encoding="utf-8"?>
<TS version="2.1" language="de_DE"><context><name>T</name>
<message><source>Open project</source><translation>Open project</translation></message>
<message><source>Start</source><translation>Start</translation></message>
<message><source>SIMC, Ctrl+R</source><translation>SIMC, Ctrl+R</translation></message>
<message><source>Run %1</source><translation>Lauf</translation></message>
<message><source>Stop</source><translation type="unfinished"></translation></message>
<message><source>Air Motor Workbench</source><translation>Air Motor Workbench</translation></message>
</context></TS>
"""


def self_test():
    """The checks on a file made to fail three of them: exit 0 when exactly those are found."""
    import os
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "sample_de.ts")
        with open(path, "w", encoding="utf-8") as f:
            f.write(SELF_TEST)
        _, problems = check(path)
    expected = ["'Open project': left in English", "'Run %1': placeholders", "'Stop': unfinished"]
    found = [e for e in expected if any(e in p for p in problems)]
    if found != expected or len(problems) != len(expected):
        print("self-test failed:", problems)
        return 1
    print("self-test: the three planted problems found, nothing else")
    return 0


def main(paths):
    failed = False
    for path in paths:
        count, problems = check(path)
        for p in problems:
            print(p)
        failed = failed or bool(problems)
        print(f"{path}: {count} entries, {len(problems)} problems")
    return 1 if failed else 0


if __name__ == "__main__":
    if sys.argv[1:] == ["--self-test"]:
        sys.exit(self_test())
    sys.exit(main(sys.argv[1:]))

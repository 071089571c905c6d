#!/usr/bin/env python3
"""Checks that the documents name what exists.

Every path in backticks or in a Markdown link in README.md and docs/*.md that starts with a
folder of the repository (lib/, apps/, tests/, scripts/, assets/, docs/, cmake/, .ci/) must
exist; placeholders (<...>, *, {...}, ...) stand for any name and are matched as globs. Every
`plenoscene <command>` named must be a command of the command line, and every option written
right after it (--name) one that command's --help lists. Usage: check_docs.py REPOSITORY PLENOSCENE
"""
import glob
import os
import re
import subprocess
import sys

FOLDERS = ("lib/", "apps/", "tests/", "scripts/", "assets/", "docs/", "cmake/", ".ci/")
CODE = re.compile(r"`([^`\n]+)`")
LINK = re.compile(r"\]\(([^)\s#]+)")
COMMAND = re.compile(r"plenoscene (simulate|brf|atmosphere|inspect|query|study|generate|list|[a-z]+)\b([^`\n]*)")


def as_glob(path):
    path = re.sub(r"<[^>]*>", "*", path)
    path = re.sub(r"\{[^}]*\}", "*", path)
    return path.replace("…", "*").replace("...", "*")


def candidates(text):
    for match in CODE.finditer(text):
        for word in match.group(1).split():
            yield word.strip(",;:()")
    for match in LINK.finditer(text):
        yield match.group(1)


def missing_paths(root, document, text):
    problems = []
    base = os.path.dirname(document)
    for word in candidates(text):
        for prefix in ("../", "./"):
            while word.startswith(prefix):
                word = word[len(prefix):]
        if not word.startswith(FOLDERS) and not os.path.exists(os.path.join(base, word)):
            continue
        if word.startswith(("http:", "https:")):
            continue
        path = word.split(":")[0]  # file.cpp:12
        pattern = as_glob(path)
        if not (glob.glob(os.path.join(root, pattern)) or glob.glob(os.path.join(base, pattern))):
            problems.append(f"{os.path.relpath(document, root)}: names {word}, which does not exist")
    return problems


def command_help(cli, command, cache={}):
    if command not in cache:
        result = subprocess.run([cli, command, "--help"], capture_output=True, text=True)
        cache[command] = result.stdout if result.returncode == 0 else None
    return cache[command]


def code_of(text):
    """The code spans and fenced blocks of a Markdown text."""
    fenced = re.findall(r"^```[^\n]*\n(.*?)^```", text, flags=re.MULTILINE | re.DOTALL)
    outside = re.sub(r"^```[^\n]*\n.*?^```", "", text, flags=re.MULTILINE | re.DOTALL)
    return fenced + [m.group(1) for m in CODE.finditer(outside)]


def unknown_commands(root, cli, document, text):
    problems = []
    for match in (m for code in code_of(text) for m in COMMAND.finditer(code)):
        command, rest = match.group(1), match.group(2)
        help_text = command_help(cli, command)
        if help_text is None:
            problems.append(f"{os.path.relpath(document, root)}: names `plenoscene {command}`, which is no command")
            continue
        for option in re.findall(r"(?<![\w-])(--[a-z][a-z0-9-]*)", rest):
            if option not in help_text and option not in ("--help", "--force", "--threads", "--version"):
                problems.append(f"{os.path.relpath(document, root)}: `plenoscene {command} {option}`: no such option")
    return problems


def main():
    root, cli = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    documents = [os.path.join(root, "README.md")] + sorted(glob.glob(os.path.join(root, "docs", "*.md")))
    problems = []
    for document in documents:
        with open(document, encoding="utf-8") as f:
            text = f.read()
        problems += missing_paths(root, document, text)
        problems += unknown_commands(root, cli, document, text)
    for p in problems:
        print(p)
    print(f"{len(documents)} documents checked, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

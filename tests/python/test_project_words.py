"""The repository speaks of the project alone: its docs, sources, scripts and scenarios date
measurements by their provenance, not by who took them or when in someone's work, cite papers
by name, and point at no path outside the repository. The docs' prose names no commit: a
results file's provenance.json does, and a table's one "How this was measured" line may."""
import os
import re
import shutil

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
THIS = os.path.relpath(os.path.abspath(__file__), ROOT)
FOLDERS = ["docs", "src", "scripts", "scenarios", "python", "bench", "examples", "cmake", "tests"]
SUFFIXES = (".md", ".cc", ".h", ".inc", ".in", ".py", ".yaml", ".sh", ".cmake", ".txt", "")
FORBIDDEN = [
    r"\b(one|another|second|third|this|that|a later|an earlier|the) session\b",
    r"\bend of the session\b",
    r"\bengineers?\b",
    r"\bthe issues?\b",
    r"\bissues? ?#?\d+\b",
    r"\bseed text\b",
    r"\.\./shared\b",
    r"\bcould not be read\b",
    r"\bfixed in\b(?! (?:the|a|an|place)\b)",
]
PATTERN = re.compile("|".join(FORBIDDEN), re.IGNORECASE)
# A commit id in the prose of a Markdown file: 7 to 40 lowercase hex digits, letters and digits
# both (so that neither a word nor a number matches).
COMMIT = re.compile(r"\b(?=[0-9a-f]*[a-f])(?=[0-9a-f]*[0-9])[0-9a-f]{7,40}\b")
MEASURED = "How this was measured"


def files(root):
    yield os.path.join(root, "README.md")
    for folder in FOLDERS:
        for d, dirs, names in os.walk(os.path.join(root, folder)):
            dirs[:] = [x for x in dirs if x not in ("__pycache__", "corpus_image", "corpus_scenario")]
            for n in names:
                path = os.path.join(d, n)
                if os.path.relpath(path, root) == THIS:
                    continue
                if n.endswith(SUFFIXES) and ("." in n or os.access(path, os.X_OK)):
                    yield path


def line_hits(line, markdown):
    m = PATTERN.search(line)
    if m:
        return m.group(0)
    if markdown and not line.lstrip().startswith(MEASURED):
        m = COMMIT.search(line)
        if m:
            return m.group(0)
    return None


def hits(root):
    out = []
    for path in files(root):
        try:
            with open(path, encoding="utf-8") as f:
                for i, line in enumerate(f, 1):
                    h = line_hits(line, path.endswith(".md"))
                    if h:
                        out.append("%s:%d: %r" % (os.path.relpath(path, root), i, h))
        except (UnicodeDecodeError, FileNotFoundError):
            continue
    return out


def test_no_words_about_the_work_instead_of_the_project():
    found = hits(ROOT)
    assert not found, "\n".join(found)


def test_the_pattern_finds_what_it_forbids():
    for text in ("measured in another session", "at the end of the session", "the issue's figures",
                 "see issue 21", "the other engineers' builds", "the seed text's eq. (29)",
                 "../shared/seed", "the detail comes from the issue that specified the laws",
                 "the poses could not be read here", "a use-after-free, fixed in 116afe4",
                 "Fixed in commit a7423a2"):
        assert line_hits(text, False), text
    for text in ("pmvs.Session(scenario)", "a Python session steps the loop", "tissue 3",
                 "a light fixed in the world", "the texture is fixed in place"):
        assert not line_hits(text, False), text
    for text in ("from a fresh clone at commit a7423a2", "(commit d8ba8f7)", "md5 6deb0348..."):
        assert line_hits(text, True), text
        assert not line_hits(text, False), text
    for text in ("1 003 869 frames", "1003869 frames", "accepted", "deadbeef", "0x7fffffff",
                 "How this was measured: at commit a7423a2 on 2 cores"):
        assert not line_hits(text, True), text


def test_a_planted_phrase_in_a_doc_fails(tmp_path):
    # A copy of the docs and the README, then one doc with the phrase planted in its prose.
    root = str(tmp_path)
    shutil.copy(os.path.join(ROOT, "README.md"), root)
    shutil.copytree(os.path.join(ROOT, "docs"), os.path.join(root, "docs"),
                    ignore=shutil.ignore_patterns("*.csv", "*.png", "*.json", "*.svg", "*.html"))
    assert hits(root) == []
    doc = os.path.join(root, "docs", "direct_laws.md")
    with open(doc, encoding="utf-8") as f:
        lines = f.readlines()
    lines.insert(5, "The detail comes from the issue that specified the laws.\n")
    with open(doc, "w", encoding="utf-8") as f:
        f.writelines(lines)
    assert hits(root) == ["docs/direct_laws.md:6: 'the issue'"]

"""The session of docs/python.md (its ```pycon blocks, run in order as one doctest) gives the
output the page shows."""
import doctest
import re

from conftest import SOURCE_DIR


def test_the_session_of_docs_python_md(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # the session writes files into the current folder
    page = (SOURCE_DIR / "docs" / "python.md").read_text()
    blocks = re.findall(r"```pycon\n(.*?)```", page, flags=re.S)
    assert len(blocks) >= 3
    parser = doctest.DocTestParser()
    test = parser.get_doctest("\n".join(blocks), {}, "docs/python.md", str(SOURCE_DIR / "docs" / "python.md"), 0)
    assert len(test.examples) >= 20
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    runner.run(test)
    assert runner.failures == 0

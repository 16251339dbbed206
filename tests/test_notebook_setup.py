"""mechrepro.book.notebook.setup: the one-call setup cell."""

import pytest
from mechrepro.book.notebook import CLAIMS_DIR_ENV, setup


def test_setup_finds_data_and_claims(root):
    nb = setup("05-spot-weld-gage-rr", root, style=False)
    assert nb.data == root / "data" / "05-spot-weld-gage-rr"
    assert len(nb.claims) > 0 and nb.claims.output_dir == root / "_build" / "claims"


def test_setup_takes_the_claims_dir_from_the_environment(root, tmp_path, monkeypatch):
    monkeypatch.setenv(CLAIMS_DIR_ENV, str(tmp_path))
    assert setup("05-spot-weld-gage-rr", root, style=False).claims.output_dir == tmp_path
    # an explicit argument wins
    assert setup("05-spot-weld-gage-rr", root, tmp_path / "x", style=False).claims.output_dir == tmp_path / "x"


def test_setup_names_a_wrong_root(tmp_path):
    with pytest.raises(FileNotFoundError, match="is root=.* the book's root"):
        setup("05-spot-weld-gage-rr", tmp_path)


def test_robustness_chart_draws_swept_claims(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    from mechrepro.book.claims import Claims, Robustness
    from mechrepro.book.plots import robustness_chart

    path = tmp_path / "claims.csv"
    path.write_text("id,quantity,published,unit,source,tolerance,basis,expect,note,passage\n"
                    "r,q,0.016,-,Fig. 6,,reconstruction,discrepancy,not printed\n"
                    "p,q,true,-,Sec. 3,,reconstruction,inconclusive,threshold\n"
                    "x,q,2,-,T,,printed,reproduce,\n")
    c = Claims("99-test", path, None)
    assert robustness_chart(c) is None  # nothing checked yet
    c.check("r", 0.0176, robustness=Robustness({"lam": [0.05, 0.2, "why"]}, 3, 0.0176, range=(0.017, 0.019),
                                               values=(0.017, 0.019, 0.0176), search={"method": "swings"}))
    c.check("p", False, robustness=Robustness({"thr": [0.01, 0.1, "why"]}, 4, False, fraction=0.25,
                                              values=(True, False, False, False)))
    c.check("x", 2)
    fig = robustness_chart(c)
    assert len(fig.axes) == 1  # one bar per swept claim: its share of the plausible box
    assert [t.get_text() for t in fig.axes[0].get_yticklabels()] == ["q (Fig. 6)", "q (Sec. 3)"]
    assert [round(p.get_width(), 2) for p in fig.axes[0].patches] == [0.0, 0.25]


def test_robustness_chart_names_evidence_classes_and_keeps_labels_apart(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    from mechrepro.book.claims import Claims, Robustness
    from mechrepro.book.plots import robustness_chart

    long = "energy efficiency at an exhaust passage diameter of"
    path = tmp_path / "claims.csv"
    path.write_text("id,quantity,published,unit,source,tolerance,basis,expect,note,passage\n"
                    f"a,{long} 20 mm,0.016,-,Fig. 10,,reconstruction,discrepancy,not printed\n"
                    f"b,{long} 30 mm,0.016,-,Fig. 10,,reconstruction,discrepancy,not printed\n")
    c = Claims("99-test", path, None)
    for cid in "ab":
        c.check(cid, 0.0176, robustness=Robustness({"lam": [0.05, 0.2, "why"]}, 3, 0.0176, range=(0.017, 0.019),
                                                   values=(0.017, 0.019, 0.0176), search={"method": "swings"}))
    ax = robustness_chart(c).axes[0]
    labels = [t.get_text() for t in ax.get_yticklabels()]
    assert len(set(labels)) == 2 and labels[0].endswith("20 mm (Fig. 10)"), labels
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["robust disagreement"]
    assert any("nor the targeted search" in t.get_text() for t in ax.texts)

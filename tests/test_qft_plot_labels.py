"""The Nichols chart's frequency labels (mechrepro.qft.plot): placed so that no two overlap, checked on the
rendered text bounding boxes."""

import control
import numpy as np
from mechrepro import qft


def _labels(ax, marks):
    names = {f"{w:g}" for w in marks}
    return [t for t in ax.texts if t.get_text() in names]


def test_frequency_labels_of_the_nichols_chart_do_not_overlap():
    pb = qft.qftex1()
    marks = np.geomspace(0.1, 1000, 60)  # far more marks than fit: neighbours crowd each other
    ax = qft.plot_nichols(pb.plants, controller=pb.published["G"], omega_marks=marks)
    fig = ax.figure
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    texts = _labels(ax, marks)
    assert 5 <= len(texts) < marks.size  # some labelled, the crowded ones left out
    boxes = [t.get_window_extent(renderer) for t in texts]
    frame = ax.get_window_extent(renderer)
    for i, a in enumerate(boxes):
        assert frame.x0 <= a.x0 and a.x1 <= frame.x1 and frame.y0 <= a.y0 and a.y1 <= frame.y1
        for b in boxes[i + 1:]:
            assert not a.overlaps(b), (a, b)
    # the default marks (the template frequencies) are all labelled, as before
    ax2 = qft.plot_nichols(pb.plants, controller=pb.published["G"])
    assert sorted(t.get_text() for t in _labels(ax2, pb.omega)) == sorted(f"{w:g}" for w in pb.omega)


def test_labels_on_a_wrapped_chart_do_not_overlap_either():
    s = control.tf("s")
    loop = 1e3 * (s + 1) / (s ** 2 * (s / 50 + 1) ** 6)
    marks = np.geomspace(0.1, 1e3, 40)
    ax = qft.plot_nichols(loop=loop, omega=np.geomspace(0.01, 1e4, 400), omega_marks=marks, wrap=True)
    ax.figure.canvas.draw()
    r = ax.figure.canvas.get_renderer()
    boxes = [t.get_window_extent(r) for t in _labels(ax, marks)]
    assert boxes and all(not a.overlaps(b) for i, a in enumerate(boxes) for b in boxes[i + 1:])

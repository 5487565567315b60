import ipywidgets as w
import matplotlib.pyplot as plt
from IPython.display import Image

import gearlib.widgets._base as base
from gearlib import GearParameters


def test_show_figure_displays_one_png(monkeypatch):
    shown = []
    monkeypatch.setattr(base, "display", shown.append)
    fig, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    base.show_figure(fig)
    plt.close(fig)
    assert len(shown) == 1 and isinstance(shown[0], Image)
    assert shown[0].data[:8] == b"\x89PNG\r\n\x1a\n"


def test_parameter_widget_shows_errors_instead_of_raising(monkeypatch):
    figures = []
    monkeypatch.setattr(base, "show_figure", figures.append)

    def draw(p: GearParameters):
        fig, ax = plt.subplots()
        ax.set_title(f"mu0={p.mu0}")
        return fig

    slider = w.FloatSlider(value=0.1, min=-1.0, max=1.0)
    box = base.parameter_widget({"mu0": slider}, draw)
    status = box.children[1]
    assert len(figures) == 1 and figures[0].axes[0].get_title() == "mu0=0.1"
    slider.value = -0.5  # outside mu0's valid range: message, no new figure
    assert "mu0" in status.value and len(figures) == 1
    slider.value = 0.2
    assert status.value == "" and figures[-1].axes[0].get_title() == "mu0=0.2"

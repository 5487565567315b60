import ipywidgets as w
import pytest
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

    cleared = []
    monkeypatch.setattr(w.Output, "clear_output", lambda self, **kw: cleared.append(kw))
    slider = w.FloatSlider(value=0.1, min=-1.0, max=1.0)
    box = base.parameter_widget({"mu0": slider}, draw)
    status = box.children[1]
    assert len(figures) == 1 and figures[0].axes[0].get_title() == "mu0=0.1"
    n = len(cleared)
    slider.value = -0.5  # outside mu0's valid range: message, the old figure cleared, no new one
    assert "mu0" in status.value and len(figures) == 1 and cleared[n:] == [{}]
    slider.value = 0.2
    assert status.value == "" and figures[-1].axes[0].get_title() == "mu0=0.2"


def test_slider_widens_its_range_for_a_value_outside_it_instead_of_clamping():
    s = base.slider("μ0", 0.5, 0.0, 0.3, 0.01)
    assert (s.min, s.max, s.value) == (0.0, 0.5, 0.5)
    assert s.layout.width == "auto" and s.layout.max_width == "48em" and not s.continuous_update
    with pytest.raises(ValueError, match="out of range"):
        base.slider("crack depth / limit", 1.2, 0.0, 0.95, 0.05, range_kind="valid")


def test_log10_slider_shows_and_announces_the_exponent():
    s = base.log10_slider("k_pair (N/m)", 6.31e6, 6.0, 9.0)
    assert s.description == "log₁₀ k_pair (N/m)" and s.value == pytest.approx(6.8, abs=1e-3)
    assert base.FROM_LOG10(s.value) == pytest.approx(6.31e6)
    with pytest.raises(ValueError, match="positive"):
        base.log10_slider("k", 0.0, 6.0, 9.0)

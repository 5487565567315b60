"""Checks shared by the figure tests."""

from __future__ import annotations

from matplotlib.figure import Figure


def assert_labelled(fig: Figure) -> None:
    """A figure with data on visible axes, every such y axis labelled and at least one x axis."""
    assert isinstance(fig, Figure)
    axes = [a for a in fig.axes if a.get_visible() and a.has_data()]
    assert axes, "figure has no axes with data"
    for ax in axes:
        assert ax.get_ylabel(), f"unlabelled y axis in {ax}"
    assert any(ax.get_xlabel() for ax in axes), "no labelled x axis"

"""Shared fixtures: the one place tests create a GL context."""

from __future__ import annotations

from pathlib import Path

import pytest

SHARED = Path(__file__).resolve().parents[2] / "shared"
SCEAUX = SHARED / "real" / "sceaux"


@pytest.fixture(scope="session")
def gl():
    """The process GLContext (llvmpipe on CI)."""
    from gltex.gl import get_context

    context = get_context()
    yield context


@pytest.fixture
def sceaux():
    """The real Sceaux Castle scene from ../shared, skipped when absent (a user's clone)."""
    if not (SCEAUX / "sparse" / "cameras.txt").is_file():
        pytest.skip(f"real scene not available at {SCEAUX}")
    return SCEAUX

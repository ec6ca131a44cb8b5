"""Fixtures for the robot tests: the built-in models, built once per session."""

from __future__ import annotations

import pytest
from robot_samples import MODELS_WITH_CLOSED_FORM

from motionstack.robot import load_robot


@pytest.fixture(scope="session")
def robots():
    return {name: load_robot(name) for name in (*MODELS_WITH_CLOSED_FORM, "arm7")}

"""Fixtures for the dynamics tests."""

import pytest

from motionstack.robot import load_robot


@pytest.fixture(scope="session")
def ur5():
    return load_robot("ur5")

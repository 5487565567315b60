import pytest

from gearlib import GearParameters


@pytest.fixture(scope="session")
def params() -> GearParameters:
    return GearParameters()

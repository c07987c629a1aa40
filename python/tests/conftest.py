# Shared fixtures of the rhap Python tests: the repository root (data, examples) and the module.
import os
import pathlib

import pytest

ROOT = pathlib.Path(os.environ.get("RHAP_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def root():
    return ROOT

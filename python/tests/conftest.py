"""The API tests run against ``aspire`` by default. With ``ASPIRE_API=clingo`` they run
against clingo's own Python module instead, which checks that the tests say what
clingo does (tests of aspire's refusals are skipped then)."""

import importlib
import os

import pytest

API = os.environ.get("ASPIRE_API", "aspire")


@pytest.fixture
def clingo():
    """The module under test, named as scripts name it."""
    return importlib.import_module(API)


def pytest_configure(config):
    config.addinivalue_line("markers", "aspire_only: a test of aspire's own behaviour")


def pytest_collection_modifyitems(config, items):
    if API == "aspire":
        return
    skip = pytest.mark.skip(reason=f"aspire's own behaviour (ASPIRE_API={API})")
    for item in items:
        if "aspire_only" in item.keywords:
            item.add_marker(skip)

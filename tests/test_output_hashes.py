"""Behaviour freeze: the bytes written for every generated vessel at r = 150, both engines.

The hashes in ``tests/data/output_hashes_r150.json`` were taken before the stage refactor
(issue #15); a change of any output byte fails here. ``python tests/output_hashes.py``
prints the same comparison by hand. All 18 reconstructions take about 3 minutes.
"""

import json

import pytest

from output_hashes import ENGINES, HASHES, output_sha256
from vesselcgal.data import catalogue_names

STORED = json.loads(HASHES.read_text())


def test_every_vessel_and_engine_has_a_stored_hash():
    assert sorted(STORED) == sorted(f"{n}/{e}" for n in catalogue_names() for e in ENGINES)


@pytest.mark.slow
@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("name", catalogue_names())
def test_output_bytes_unchanged(name, engine):
    assert output_sha256(name, engine) == STORED[f"{name}/{engine}"]

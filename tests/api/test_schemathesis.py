"""Property-based requests from the service's OpenAPI schema (schemathesis), sent to the
running server: valid and invalid data for every operation; no answer is a server error,
and every status, content type and body is the documented one. Bounded: a few examples per
operation, invalid bodies too, some 40 requests in all."""

from __future__ import annotations

import pytest
import schemathesis
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st
from schemathesis.checks import not_a_server_error
from schemathesis.generation import GenerationMode
from schemathesis.specs.openapi.checks import (
    content_type_conformance,
    negative_data_rejection,
    response_schema_conformance,
    status_code_conformance,
)

from a2ml_tamp.api.main import create_app
from tests.api.conftest import Service

SCHEMA = schemathesis.openapi.from_dict(create_app().openapi())  # what /openapi.json serves
OPERATIONS = [result.ok() for result in SCHEMA.get_all_operations()]
CHECKS = [
    not_a_server_error,
    status_code_conformance,
    content_type_conformance,
    response_schema_conformance,
]


# invalid data for every operation that takes a body (a path's string takes any string)
CASES = [(operation, GenerationMode.POSITIVE) for operation in OPERATIONS] + [
    (operation, GenerationMode.NEGATIVE) for operation in OPERATIONS if operation.method == "post"
]


@pytest.mark.slow
@pytest.mark.parametrize(
    ("operation", "mode"), CASES, ids=[f"{o.label} {m.value}" for o, m in CASES]
)
def test_no_input_gives_a_server_error(
    service: Service, operation: schemathesis.APIOperation, mode: GenerationMode
) -> None:
    checks = [*CHECKS, negative_data_rejection] if mode is GenerationMode.NEGATIVE else CHECKS

    @settings(
        max_examples=4,
        deadline=None,
        phases=[Phase.generate],
        suppress_health_check=list(HealthCheck),
        database=None,
    )
    @given(data=st.data())
    def run(data: st.DataObject) -> None:
        case = data.draw(operation.as_strategy(generation_mode=mode))
        case.call_and_validate(base_url=service.url, checks=checks, timeout=60)

    run()

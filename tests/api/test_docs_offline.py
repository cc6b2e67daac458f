"""/docs works air-gapped: its script and style come from the installed fastapi-offline
package. A headless Chromium (tests/outputs/chromium.py) opens it; every request the page
makes goes to the server itself, and the page lists the endpoints."""

from __future__ import annotations

import httpx

from tests.api.conftest import Service
from tests.outputs.chromium import open_page
from tests.system_programs import require_program

ENDPOINTS = ["/plan", "/plans/{plan_id}", "/jobs", "/jobs/{job_id}", "/jobs/{job_id}/events"]


def test_the_docs_page_needs_no_network(client: httpx.Client) -> None:
    page = client.get("/docs").text
    assert "cdn" not in page.lower() and "/static-offline-docs/swagger-ui-bundle.js" in page
    assert client.get("/static-offline-docs/swagger-ui-bundle.js").status_code == 200
    redoc = client.get("/redoc").text
    assert "fonts.googleapis" not in redoc and "cdn" not in redoc.lower()


def test_the_docs_page_lists_the_endpoints_in_chromium_offline(service: Service) -> None:
    require_program("chromium")
    with open_page(f"{service.url}/docs", timeout=60) as page:
        listed: list[str] = []
        for _ in range(100):  # Swagger UI renders after it fetched /openapi.json
            listed = page.evaluate(
                "Array.from(document.querySelectorAll('.opblock-summary-path'))"
                ".map(e => e.getAttribute('data-path'))"
            )
            if len(listed) >= 10:
                break
            page.settle(0.1)
        assert set(ENDPOINTS) <= set(listed), listed
        outside = [url for url in page.requests() if not url.startswith(service.url)]
        assert outside == [], outside  # nothing from a CDN: it works with the network off
        assert page.problems() == []

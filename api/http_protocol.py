"""uvicorn's HTTP protocol with JSON answers to requests it cannot parse (a bad
Content-Length, a broken request line): the same ErrorResponse body as every other error,
where uvicorn writes plain text. `a2ml-tamp serve` uses it; with uvicorn itself:
`uvicorn --http a2ml_tamp.api.http_protocol:JsonErrorsH11Protocol a2ml_tamp.api.main:app`.
"""

from __future__ import annotations

import json

import h11
from uvicorn.protocols.http.h11_impl import H11Protocol


def bad_request_body(reason: str) -> bytes:
    return json.dumps(
        {
            "error": "invalid_request",
            "message": f"the HTTP request cannot be parsed: {reason}",
            "location": {"source": "<request>", "field": "http"},
        }
    ).encode("utf-8")


class JsonErrorsH11Protocol(H11Protocol):
    """H11Protocol whose 400 answers are JSON (module docstring)."""

    def send_400_response(self, msg: str) -> None:
        body = bad_request_body(msg.rstrip(".").lower())
        headers = [
            (b"content-type", b"application/json"),
            (b"content-length", str(len(body)).encode("ascii")),
            (b"connection", b"close"),
        ]
        self.transport.write(self.conn.send(h11.Response(status_code=400, headers=headers)))
        self.transport.write(self.conn.send(h11.Data(data=body)))
        self.transport.write(self.conn.send(h11.EndOfMessage()))
        self.transport.close()

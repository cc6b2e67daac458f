"""A cap on the size of request bodies (ASGI middleware): 413 with a JSON body beyond it,
and on the time they take to arrive: 408 once it passes the largest budget.

A declared Content-Length over the cap is answered at once, before anything is read; a body
sent without one (chunked) is counted as it arrives and refused when it passes the cap. Each
request is stamped with its arrival (`request.state.received_at`, epoch seconds): a plan's
budget counts from then, reading its body included.
"""

from __future__ import annotations

import asyncio
import json
import time
from collections.abc import Callable

from fastapi import HTTPException
from starlette.types import ASGIApp, Message, Receive, Scope, Send


def too_large_message(max_bytes: int) -> str:
    return f"the request body is larger than this server takes ({max_bytes} bytes)"


class BodySizeLimit:
    """Refuse request bodies over `max_bytes()` (read per request: the settings may be
    replaced after the app is built, as tests do through dependency_overrides)."""

    def __init__(
        self, app: ASGIApp, max_bytes: Callable[[], int], max_wait_s: Callable[[], float]
    ) -> None:
        self.app = app
        self.max_bytes = max_bytes
        self.max_wait_s = max_wait_s

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        scope.setdefault("state", {})["received_at"] = time.time()
        limit = self.max_bytes()
        reading_ends = time.monotonic() + self.max_wait_s()
        declared = dict(scope.get("headers") or ()).get(b"content-length")
        if declared is not None and declared.isdigit() and int(declared) > limit:
            await self._refuse(send, limit)
            return
        received = 0

        body_done = False

        async def counting_receive() -> Message:
            nonlocal received, body_done
            if body_done:  # after the body: only a disconnect comes, whenever it does
                return await receive()
            try:
                message = await asyncio.wait_for(receive(), reading_ends - time.monotonic())
            except TimeoutError:
                raise HTTPException(
                    408, "the request body took longer to arrive than any plan may take"
                ) from None
            body_done = message["type"] != "http.request" or not message.get("more_body")
            if message["type"] == "http.request":
                received += len(message.get("body", b""))
                if received > limit:
                    # FastAPI lets an HTTPException from the body stream through as it is
                    raise HTTPException(413, too_large_message(limit))
            return message

        await self.app(scope, counting_receive, send)

    @staticmethod
    async def _refuse(send: Send, limit: int) -> None:
        body = json.dumps(
            {"error": "request_too_large", "message": too_large_message(limit)}
        ).encode("utf-8")
        await send(
            {
                "type": "http.response.start",
                "status": 413,
                "headers": [
                    (b"content-type", b"application/json"),
                    (b"content-length", str(len(body)).encode("ascii")),
                    (b"connection", b"close"),
                ],
            }
        )
        await send({"type": "http.response.body", "body": body})

"""The last plan results this server computed, by id, for GET /plans/{id} and its viewer.

Bounded: the oldest result goes when one more than `capacity` is added. In memory only: a
result is the client's to keep (it is self-contained); the store lets a browser open its
viewer page without posting it back.
"""

from __future__ import annotations

import uuid
from collections import OrderedDict
from typing import Any


class PlanStore:
    """Up to `capacity` plan results, the most recent kept."""

    def __init__(self, capacity: int) -> None:
        if capacity < 1:
            raise ValueError("a plan store keeps at least one result")
        self.capacity = capacity
        self._results: OrderedDict[str, dict[str, Any]] = OrderedDict()

    def add(self, result: dict[str, Any]) -> str:
        """Keep `result`; its new id."""
        plan_id = uuid.uuid4().hex
        self._results[plan_id] = result
        while len(self._results) > self.capacity:
            self._results.popitem(last=False)
        return plan_id

    def get(self, plan_id: str) -> dict[str, Any] | None:
        return self._results.get(plan_id)

    def __len__(self) -> int:
        return len(self._results)

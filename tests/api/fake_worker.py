"""A stand-in planning worker for the pool's tests: worker.py's protocol, none of its work.

A job's problem text says what to do: "crash" ends the process mid-plan; "crash-once:PATH"
ends it unless PATH exists (and creates it), so the next worker succeeds; "sleep:S" answers
after S seconds; anything else answers a solved result at once. Each job sends one event.
"""

from __future__ import annotations

import json
import os
import sys
import time
from pathlib import Path


def main() -> None:
    print(json.dumps({"ready": True, "pid": os.getpid()}), flush=True)
    for line in sys.stdin:
        job = json.loads(line)
        what = str(job["problem"].get("text", ""))
        print(json.dumps({"event": {"type": "action", "index": 1}}), flush=True)
        if what == "crash":
            os._exit(1)
        if what.startswith("crash-once:"):
            marker = Path(what.split(":", 1)[1])
            if not marker.exists():
                marker.write_text("crashed")
                os._exit(1)
        if what.startswith("sleep:"):
            time.sleep(float(what.split(":", 1)[1]))
        print(json.dumps({"ok": True, "result": {"status": "solved"}}), flush=True)


if __name__ == "__main__":
    main()

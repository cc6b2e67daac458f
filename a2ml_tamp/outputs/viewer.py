"""The plan viewer: one self-contained HTML page that animates a plan result.

The page holds everything it needs — the animation payload (`a2ml_tamp.outputs.animation`:
the arm's collision shapes posed at every frame by forward kinematics, the obstacles, the
objects riding with the hand while carried) as inline JSON, and the renderer `viewer.js`
beside this module (a small canvas-2D renderer with an orbit camera) — and loads nothing
from the network, so it opens offline and from a file. Controls: play/pause (space), a time
slider (← → step a frame), playback speed; drag to orbit, shift- or right-drag to pan, the
wheel to zoom, double-click to reset the camera. The current action, its segment (solver,
status, times) and the segment's A²ML notation are shown as the animation runs.

`viewer_html(data)` returns the page (the HTTP service serves it as is);
`write_viewer(data, path)` writes it.
"""

from __future__ import annotations

import html
import json
from pathlib import Path
from string import Template
from typing import Any

from a2ml_tamp.errors import A2mlError
from a2ml_tamp.outputs.animation import DEFAULT_FPS, animation_payload

SCRIPT_PATH = Path(__file__).with_name("viewer.js")

_PAGE = Template("""<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta http-equiv="Content-Security-Policy"
      content="default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline';
               img-src data:">
<link rel="icon" href="data:,">
<title>$title</title>
<style>
  html, body { margin: 0; height: 100%; font: 14px system-ui, sans-serif; color: #1d2630; }
  body { display: flex; flex-direction: column; background: #f4f6f8; }
  header { padding: 8px 14px; background: #1d2630; color: #f4f6f8; display: flex;
           gap: 16px; align-items: baseline; flex-wrap: wrap; }
  header h1 { font-size: 16px; margin: 0; font-weight: 600; }
  #status { opacity: 0.8; font-size: 13px; }
  main { flex: 1; position: relative; min-height: 200px; }
  #view { position: absolute; inset: 0; width: 100%; height: 100%; cursor: grab;
          touch-action: none; }
  #info { position: absolute; left: 12px; top: 10px; max-width: calc(100% - 24px);
          background: rgba(255, 255, 255, 0.86); border-radius: 6px; padding: 6px 10px;
          pointer-events: none; }
  #action { font-weight: 600; }
  #segment { font-size: 13px; }
  #notation { font: 12px ui-monospace, monospace; white-space: nowrap; overflow: hidden;
              text-overflow: ellipsis; max-width: 70vw; color: #3a4652; }
  #help { position: absolute; right: 12px; bottom: 8px; font-size: 12px; color: #66727e;
          pointer-events: none; }
  footer { display: flex; gap: 12px; align-items: center; padding: 8px 14px;
           background: #e3e8ed; }
  #time { flex: 1; }
  #clock { font-variant-numeric: tabular-nums; min-width: 9em; text-align: right; }
  button { min-width: 6.5em; }
</style>
</head>
<body>
<header><h1 id="title">a2ml-tamp plan</h1><span id="status"></span></header>
<main>
  <canvas id="view" aria-label="3D view of the arm and the scene"></canvas>
  <div id="info"><div id="action"></div><div id="segment"></div><div id="notation"></div></div>
  <div id="help">drag: orbit · shift-drag: pan · wheel: zoom · double-click: reset ·
    space: play</div>
</main>
<footer>
  <button id="play" type="button">▶ play</button>
  <input id="time" type="range" min="0" max="1" step="any" value="0" aria-label="time">
  <span id="clock"></span>
  <label>speed <select id="speed">
    <option value="0.25">0.25×</option><option value="0.5">0.5×</option>
    <option value="1" selected>1×</option><option value="2">2×</option>
  </select></label>
</footer>
<script type="application/json" id="a2ml-data">$payload</script>
<script>
$script
</script>
</body>
</html>
""")


def _inline_json(value: Any) -> str:
    """JSON safe inside a <script> element: no '<', '>' or '&' appear literally."""
    text = json.dumps(value, separators=(",", ":"), allow_nan=False)
    return text.replace("<", "\\u003c").replace(">", "\\u003e").replace("&", "\\u0026")


def viewer_html(data: dict[str, Any], fps: float = DEFAULT_FPS) -> str:
    """The self-contained viewer page of plan result `data` (module docstring)."""
    payload = animation_payload(data, fps)
    meta = payload["meta"]
    title = f"a2ml-tamp — {meta['robot']} {meta['domain']}/{meta['problem']} ({meta['status']})"
    script = SCRIPT_PATH.read_text(encoding="utf-8")
    if "</script" in script.lower():
        raise A2mlError(f"{SCRIPT_PATH} must not contain '</script'")
    return _PAGE.substitute(title=html.escape(title), payload=_inline_json(payload), script=script)


def write_viewer(data: dict[str, Any], path: Path) -> None:
    """Write the viewer page of plan result `data` to `path` (module docstring)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(viewer_html(data), encoding="utf-8")

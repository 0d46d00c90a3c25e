"""Figures are drawn off-screen, on matplotlib figures of their own: the backend the user's
process chose (a notebook's, say) and pyplot are left alone (issue 14)."""

from __future__ import annotations

import subprocess
import sys

CODE = r"""
import sys
from pathlib import Path
import matplotlib
matplotlib.use("svg")  # the user's choice, before anything of imm_ident draws
import numpy as np
from imm_ident import plotting
from imm_ident.sim.response import Response

out = Path(sys.argv[1])
x = np.linspace(0.0, 1.0, 50)
paths = [plotting.fit_figure(out, "fit", x=x, y=x**2, model_y=x**2 + 0.01, segments=[(0.2, 0.4)])]
plt = plotting.pyplot()  # as the fitters draw: plt.subplots(...), then plotting.save
fig, (a, b) = plt.subplots(2, 1, figsize=(4, 3), height_ratios=[2, 1])
a.plot(x, x)
paths.append(plotting.save(fig, out, "subplots"))
fig = Response(t=x, signals={"a": x, "b": 2 * x}, phases=(("one", 0.0, 0.5),)).plot()
fig.savefig(out / "response.png")
paths.append(out / "response.png")
assert matplotlib.get_backend() == "svg", matplotlib.get_backend()
assert "matplotlib.pyplot" not in sys.modules, "pyplot was imported"
for p in paths:
    assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", p
print("ok")
"""


def test_figures_leave_the_backend_and_pyplot_alone(tmp_path):
    r = subprocess.run([sys.executable, "-c", CODE, str(tmp_path)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "ok"

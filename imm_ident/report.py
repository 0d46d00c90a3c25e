"""The calibration report: one self-contained HTML file (images embedded, no network)."""

from __future__ import annotations

import base64
import html
import math
from pathlib import Path
from typing import Any


def _img(path: Path) -> str:
    data = base64.b64encode(Path(path).read_bytes()).decode("ascii")
    return f'<img alt="{html.escape(Path(path).stem)}" src="data:image/png;base64,{data}">'


def _num(v: Any) -> str:
    if v is None:
        return "&ndash;"
    if isinstance(v, float):
        if not math.isfinite(v):
            return "&ndash;"
        return f"{v:.5g}"
    return html.escape(str(v))


def _pct(share: float) -> str:
    return "&ndash;" if share is None or not math.isfinite(share) else f"{100 * share:.1f} %"


_CSS = """
body{font-family:system-ui,sans-serif;margin:2em;max-width:1100px;color:#222}
h1{margin-bottom:.2em} .verdict{font-size:1.4em;font-weight:bold;padding:.4em .8em;border-radius:.3em;display:inline-block}
.pass{background:#d8f5d8;color:#135c13} .fail{background:#fbdada;color:#8a1111}
table{border-collapse:collapse;margin:.6em 0} td,th{border:1px solid #ccc;padding:.25em .6em;text-align:right}
th{background:#f3f3f3} td.l,th.l{text-align:left} img{max-width:100%;border:1px solid #eee;margin:.4em 0}
.warn{color:#8a5a00} section{margin-top:1.6em}
"""


def _account_cells(a: Any) -> str:
    """The identifiability cells of a parameter's row: status with its reason, the 95 % interval."""
    if a is None:
        return "<td></td><td></td>"
    cls = {"determined": "pass", "weak": "warn", "undetermined": "fail"}[a.status]
    status = f"<td class='l {cls}'>{a.status}" + (f": {html.escape(a.reason)}" if a.reason else "") + "</td>"
    if a.interval is None:
        return status + "<td>&ndash;</td>"
    lo, hi = a.interval
    flag = {"lower": "(bound) ", "upper": " (bound)"}
    text = f"{'(bound) ' if 'lower' in a.bound_hits else ''}{_num(lo)} .. {_num(hi)}{flag['upper'] if 'upper' in a.bound_hits else ''}"
    return status + f"<td title='{html.escape(a.interval_method or '')}'>{text}<br><small>{html.escape(a.interval_method or '')}</small></td>"


def write_report(path: Path, outcome: Any) -> Path:
    """Write `outcome` (a `calibration.MachineOutcome`) as HTML to `path`."""
    o = outcome
    parts = [f"<!doctype html><html><head><meta charset='utf-8'><title>imm-ident: {html.escape(o.machine)}</title>",
             f"<style>{_CSS}</style></head><body>"]
    parts.append(f"<h1>Calibration of {html.escape(o.machine)}</h1>")
    verdict = "PASS" if o.passed else "FAIL"
    parts.append(f"<p id='verdict' class='verdict {'pass' if o.passed else 'fail'}'>{verdict}: {html.escape(o.summary())}</p>")
    parts.append(f"<p>recipe <code>{html.escape(str(o.recipe))}</code>; profile <code>{html.escape(str(o.profile_path))}</code>; "
                 f"imm-ident {html.escape(o.tool)}; {o.seconds:.1f} s</p>")

    for f in o.fits:
        parts.append(f"<section><h2>fit {html.escape(f.subsystem)} <small>({'ok' if f.ok else 'FAILED'}, {f.seconds:.2f} s)</small></h2>")
        if f.error:
            parts.append(f"<p class='fail'>{html.escape(f.error)}</p>")
        r = f.result
        if r is not None:
            parts.append(f"<p>section <code>{html.escape('.'.join(r.section))}</code>; method: {html.escape(r.method)}; "
                         f"logs: {', '.join(html.escape(Path(p).name) for p in f.logs)}</p>")
            parts.append("<table><tr><th class='l'>parameter</th><th>value</th><th>stderr</th><th class='l'>unit</th>"
                         + ("<th>baseline</th><th>drift</th>" if o.baseline else "") + "<th class='l'>note</th>"
                         + "<th class='l'>identifiability</th><th>95 % interval</th></tr>")
            for name, e in r.params.items():
                row = f"<tr><td class='l'>{html.escape(name)}</td><td>{_num(e.value)}</td><td>{_num(e.stderr)}</td><td class='l'>{html.escape(e.unit)}</td>"
                if o.baseline:
                    b = o.baseline_value(r.section, name)
                    drift = None if b in (None, 0) else (e.value - b) / abs(b) * 100
                    row += f"<td>{_num(b)}</td><td>{'&ndash;' if drift is None else f'{drift:+.2f} %'}</td>"
                row += f"<td class='l'>{html.escape(e.note or '')}</td>" + _account_cells(r.identifiability.get(name)) + "</tr>"
                parts.append(row)
            for name, a in r.identifiability.items():  # undetermined and not written: in the account only
                if name not in r.params:
                    parts.append(f"<tr><td class='l'>{html.escape(name)}</td><td colspan='3'>not written</td>"
                                 + ("<td></td><td></td>" if o.baseline else "") + "<td></td>" + _account_cells(a) + "</tr>")
            for name, d in r.nested_params().items():
                parts.append(f"<tr><td class='l'>{html.escape(name)}</td><td>{_num(d.get('value'))}</td><td>{_num(d.get('stderr'))}</td>"
                             f"<td class='l'>{html.escape(str(d.get('unit', '')))}</td>" + ("<td></td><td></td>" if o.baseline else "")
                             + f"<td class='l'>{html.escape(str(d.get('note') or ''))}</td>"
                             + _account_cells(r.identifiability.get(name)) + "</tr>")
            for name, c in r.curves.items():
                parts.append(f"<tr><td class='l'>{html.escape(name)}</td><td colspan='3'>curve, {len(c.x)} knots, "
                             f"{_num(min(c.x))}..{_num(max(c.x))} [{html.escape(c.x_unit)}]</td>"
                             + ("<td></td><td></td>" if o.baseline else "") + f"<td class='l'>{html.escape(c.note or '')}</td><td></td><td></td></tr>")
            parts.append("</table>")
            todo = [(k, a.next_experiment) for k, a in r.identifiability.items() if a.status != "determined" and a.next_experiment]
            if todo:
                parts.append("<p>what would inform the parameters not determined:</p><ul class='next'>"
                             + "".join(f"<li><code>{html.escape(k)}</code>: {html.escape(t)}</li>" for k, t in todo) + "</ul>")
            if r.metrics:
                parts.append("<p>" + ", ".join(f"{html.escape(k)} = {_num(v)}" for k, v in r.metrics.items()) + "</p>")
            for w in r.warnings:
                parts.append(f"<p class='warn'>warning: {html.escape(w)}</p>")
        if f.plot_error:
            parts.append(f"<p class='warn'>{html.escape(f.plot_error)}</p>")
        for p in f.plots:
            parts.append(_img(p))
        parts.append("</section>")

    if o.truth_checks:
        parts.append("<section><h2>recovered parameters against the truth</h2><table><tr><th class='l'>parameter</th>"
                     "<th>fitted</th><th>true</th><th>error</th><th>tolerance</th><th>result</th></tr>")
        for tc in o.truth_checks:
            parts.append(f"<tr><td class='l'>{html.escape(tc.key)}</td><td>{_num(tc.fitted)}</td><td>{_num(tc.true)}</td>"
                         f"<td>{html.escape(tc.error_text)}</td><td>{html.escape(tc.tolerance)}</td>"
                         + ("<td class='pass'>pass</td></tr>" if tc.passed else
                            f"<td class='warn'>known to miss: {html.escape(tc.known)}</td></tr>" if tc.known is not None else
                            "<td class='fail'>FAIL</td></tr>"))
        parts.append("</table></section>")

    if o.validations:
        parts.append("<section><h2>validation</h2>")
        for v in o.validations:
            parts.append(f"<h3>{html.escape(Path(v.log).name)}</h3>")
            if v.error:
                parts.append(f"<p class='fail'>{html.escape(v.error)}</p>")
            bands = getattr(v, "bands", None)
            shown = bands.channels if bands is not None else {}
            parts.append("<table><tr><th class='l'>channel</th><th>fit %</th><th>threshold</th><th>rmse</th>"
                         "<th>max error</th><th>at [s]</th>"
                         + ("<th>in 95 % band</th><th>in band with noise</th>" if shown else "") + "<th>result</th></tr>")
            for c in v.channels:
                m = c.overall
                b = shown.get(c.channel)
                share = "" if not shown else (f"<td>{_pct(b.inside)}</td><td>{_pct(b.inside_with_noise)}</td>" if b is not None
                                              else "<td>&ndash;</td><td>&ndash;</td>")
                parts.append(f"<tr><td class='l'>{html.escape(c.channel)} [{html.escape(c.unit)}]</td><td>{_num(m.fit_percent)}</td>"
                             f"<td>{_num(c.threshold)}</td><td>{_num(m.rmse)}</td><td>{_num(m.max_error)}</td>"
                             f"<td>{_num(m.max_error_time)}</td>{share}<td class='{'pass' if c.passed else 'fail'}'>{'pass' if c.passed else 'FAIL'}</td></tr>")
            parts.append("</table>")
            if bands is not None:
                parts.append(f"<p class='bands'>{html.escape(bands.line())}. The band holds the simulated outputs of the "
                             "parameter sets drawn from the profile's standard errors (their uncertainty, not the sensors' "
                             "noise); with noise, each half-width is combined with 1.96 times the channel's noise.</p>")
            for p in v.plots:
                parts.append(_img(p))
        parts.append("</section>")
    parts.append("</body></html>")
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text("\n".join(parts), encoding="utf-8")
    tmp.replace(path)
    return path

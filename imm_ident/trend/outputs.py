"""What `imm-ident trend` shows: text, JUnit cases, the HTML pages with their figures."""

from __future__ import annotations

import base64
import html
import io
from pathlib import Path
from typing import Sequence

import numpy as np

from imm_ident.trend.charts import Alarm, K, LAMBDA, SYMPTOMS
from imm_ident.trend.machine import MachineTrend
from imm_ident.trend.profiles import Track


def text(results: Sequence[MachineTrend]) -> str:
    """The plain-text summary of `imm-ident trend`."""
    lines = []
    for r in results:
        span = f"{r.baseline.day} .. {r.profiles[-1].day}" if r.profiles else r.baseline.day
        lines.append(f"{r.machine} ({r.drive}): {1 + len(r.profiles)} profiles, {span}; baseline {r.baseline.path}")
        lines.append(f"  {len(r.tracks)} series charted, {len(r.uncharted)} parameters not charted; "
                     f"false-alarm rate {r.false_alarm_rate:g} for the machine ({r.alpha:.2g} per series)")
        for a in r.alarms:
            lines.append(f"  ALARM {a.parameter}: {a.direction} by {a.size:+.4g} {a.unit} (z = {a.z:+.1f}) "
                         f"from {a.first_profile} ({a.created[:10]}, {a.chart})")
        for s in r.symptoms:
            lines.append(f"  symptom: {s['pattern']} ({', '.join(s['parameters'])}): {s['cause']}")
        for a in r.unexplained:
            lines.append(f"  no known pattern: {a.parameter} {a.direction}")
        if not r.alarms:
            lines.append("  no alarm")
    return "\n".join(lines)


def junit_cases(results: Sequence[MachineTrend]) -> list:
    """One JUnit case per parameter: failed on an alarm, skipped when not charted."""
    from imm_ident.junit import Case

    cases = []
    for r in results:
        for t in r.tracks:
            fail = None
            if t.alarm is not None:
                a = t.alarm
                fail = f"{a.direction} by {a.size:+.4g} {a.unit} (z = {a.z:+.1f}) from {a.first_profile} ({a.chart})"
            cases.append(Case(r.machine, f"trend {t.label}", 0.0, fail))
        for u in r.uncharted:
            cases.append(Case(r.machine, f"trend {u.parameter}", 0.0, skipped=f"not charted: {u.reason}"))
    return cases


def _png(fig) -> str:
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    buf = io.BytesIO()
    FigureCanvasAgg(fig)
    fig.tight_layout()
    fig.savefig(buf, format="png", dpi=90)
    return "data:image/png;base64," + base64.b64encode(buf.getvalue()).decode("ascii")


def _ticks(ax, r: MachineTrend, labels: bool) -> None:
    """The profiles' days on the x axis (0: the baseline), labelled on the bottom row."""
    days = [r.baseline.day] + [d.day for d in r.profiles]
    step = max(1, len(days) // 12)
    ax.set_xticks(range(0, len(days), step))
    ax.set_xticklabels(days[::step] if labels else [], rotation=45, ha="right", fontsize=6)


def _position(r: MachineTrend, t: Track) -> list[int]:
    order = {d.path: i + 1 for i, d in enumerate(r.profiles)}
    return [order[d.path] for d in t.profiles]


def figure_of(r: MachineTrend, tracks: Sequence[Track]) -> str:
    """One figure per group of series (a section's scalars, or a curve's knots) as a
    data: URL: per scalar its values with their errors and the baseline, and its charts
    with their limits; a curve's knots share one panel of charts scaled by their limits."""
    from matplotlib.figure import Figure

    knots = tracks[0].x is not None
    rows = 1 if knots else len(tracks)
    fig = Figure(figsize=(9.0, 1.0 + 2.0 * rows))
    axes = fig.subplots(rows, 2, squeeze=False)
    for row, t in enumerate([tracks[0]] if knots else tracks):
        a_val, a_chart = axes[row]
        if knots:
            for t_k in tracks:
                pos = _position(r, t_k)
                a_val.errorbar(pos, t_k.values, yerr=t_k.stderr, fmt=".", ms=3, lw=0.6)
                ratio = np.maximum(np.abs(t_k.ewma) / t_k.ewma_limit, np.maximum(t_k.cusum_hi, t_k.cusum_lo) / t_k.h)
                a_chart.plot(pos, ratio, "-", lw=1.4 if t_k.alarm else 0.6, color="C3" if t_k.alarm else "0.5")
            a_chart.axhline(1.0, color="C3", ls="--", lw=0.8, label="limit")
            a_chart.set_ylabel("statistic / limit", fontsize=7)
            a_val.set_title(f"{t.group} at the baseline's {len(tracks)} knots [{t.unit}]", fontsize=8)
            a_chart.set_title("EWMA and CUSUM of every knot, over its limit", fontsize=8)
        else:
            pos = _position(r, t)
            a_val.errorbar([0], [t.base_value], yerr=[t.base_stderr], fmt="s", ms=4, color="k", label="baseline")
            a_val.errorbar(pos, t.values, yerr=t.stderr, fmt="o", ms=3, lw=0.8, color="C0", label="profiles")
            a_val.axhline(t.base_value, color="k", lw=0.5)
            a_val.set_title(f"{t.name} [{t.unit}]", fontsize=8)
            a_chart.plot(pos, t.z, ".", color="0.6", label="z")
            a_chart.plot(pos, t.ewma, "-", color="C0", label=f"EWMA (L = {t.L:.2f})")
            a_chart.plot(pos, t.ewma_limit, ":", color="C0", lw=0.8)
            a_chart.plot(pos, -t.ewma_limit, ":", color="C0", lw=0.8)
            a_chart.plot(pos, t.cusum_hi, "-", color="C1", label=f"CUSUM (h = {t.h:.2f})")
            a_chart.plot(pos, -t.cusum_lo, "-", color="C1")
            a_chart.axhline(t.h, color="C1", ls="--", lw=0.8)
            a_chart.axhline(-t.h, color="C1", ls="--", lw=0.8)
            a_chart.set_ylabel("combined std. errors", fontsize=7)
            if row == 0:
                a_chart.legend(fontsize=6, loc="upper left")
        alarm = next((x for x in tracks if x.alarm), None) if knots else (t if t.alarm else None)
        if alarm is not None:
            i = 1 + [d.path for d in r.profiles].index(Path(alarm.alarm.first_profile))
            for ax in (a_val, a_chart):
                ax.axvline(i, color="C3", lw=1.0, alpha=0.7)
        for ax in (a_val, a_chart):
            ax.grid(alpha=0.3)
            ax.tick_params(labelsize=6)
            _ticks(ax, r, labels=row == rows - 1)
    return _png(fig)


def _groups(r: MachineTrend) -> dict[str, list[Track]]:
    out: dict[str, list[Track]] = {}
    for t in r.tracks:
        out.setdefault(t.group, []).append(t)
    return out


_CSS_EXTRA = ".alarm{background:#fbdada} .quiet{color:#666}"


def _page(title: str, body: list[str]) -> str:
    from imm_ident.report import _CSS

    return (f"<!doctype html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>"
            f"<style>{_CSS}{_CSS_EXTRA}</style></head><body>" + "\n".join(body) + "</body></html>")


def _alarm_table(alarms: Sequence[Alarm], with_machine: bool = False) -> str:
    head = ("<th class='l'>machine</th>" if with_machine else "") + ("<th class='l'>parameter</th><th class='l'>first profile</th>"
                                                                       "<th class='l'>created</th><th>direction</th><th>size</th>"
                                                                       "<th class='l'>unit</th><th>z</th><th class='l'>chart</th>")
    rows = [f"<table><tr>{head}</tr>"]
    for a in alarms:
        rows.append("<tr class='alarm'>" + (f"<td class='l'>{html.escape(a.machine)}</td>" if with_machine else "")
                    + f"<td class='l'>{html.escape(a.parameter)}</td><td class='l'>{html.escape(a.first_profile)}</td>"
                    f"<td class='l'>{a.created}</td><td>{a.direction}</td><td>{a.size:+.4g}</td>"
                    f"<td class='l'>{html.escape(a.unit)}</td><td>{a.z:+.1f}</td><td class='l'>{a.chart}</td></tr>")
    rows.append("</table>")
    return "".join(rows)


def _symptom_table(r: MachineTrend) -> str:
    rows = ["<table><tr><th class='l'>pattern</th><th class='l'>parameters</th><th class='l'>points at</th><th class='l'>seen</th></tr>"]
    seen = {s["pattern"]: s for s in r.symptoms}
    for s in SYMPTOMS:
        hit = seen.get(s.pattern)
        rows.append(f"<tr{' class=alarm' if hit else ''}><td class='l'>{html.escape(s.pattern)}</td>"
                    f"<td class='l'>{html.escape(', '.join(s.parameters))}</td><td class='l'>{html.escape(s.cause)}</td>"
                    f"<td class='l'>{html.escape(', '.join(hit['parameters'])) if hit else '&ndash;'}</td></tr>")
    rows.append("</table>")
    return "".join(rows)


def machine_page(r: MachineTrend) -> str:
    """The HTML page of one machine: profiles, alarms, symptoms, method, every chart."""
    b = [f"<h1>Trend of {html.escape(r.machine)}</h1>"]
    verdict = f"{len(r.alarms)} alarm{'s' if len(r.alarms) != 1 else ''}" if r.alarms else "no alarm"
    b.append(f"<p class='verdict {'fail' if r.alarms else 'pass'}'>{verdict}</p>")
    b.append(f"<p>{1 + len(r.profiles)} profiles of drive <code>{r.drive}</code>; baseline "
             f"<code>{html.escape(str(r.baseline.path))}</code> ({r.baseline.created}).</p>")
    b.append(f"<p>Method: the deviation of each fitted value from the baseline in combined standard errors, "
             f"z = (x - x_b) / sqrt(s^2 + s_b^2); an EWMA (lambda = {LAMBDA}) with limits L sd_i and a CUSUM "
             f"(k = {K}) with limit h, both calibrated so that the machine, if none of its parameters changes, raises an "
             f"alarm over this series with probability {r.false_alarm_rate:g} ({len(r.tracks)} series, "
             f"{r.alpha:.2g} each). A parameter without a standard error is not charted.</p>")
    if r.alarms:
        b.append("<section><h2>alarms</h2>" + _alarm_table(r.alarms) + "</section>")
    b.append("<section><h2>fault symptoms</h2>" + _symptom_table(r))
    if r.unexplained:
        b.append("<p class='warn'>alarms that match no known pattern: "
                 + html.escape(", ".join(f"{a.parameter} {a.direction}" for a in r.unexplained)) + "</p>")
    b.append("</section><section><h2>profiles</h2><table><tr><th class='l'>#</th><th class='l'>profile</th><th class='l'>created</th></tr>")
    for i, d in enumerate([r.baseline] + r.profiles):
        b.append(f"<tr><td class='l'>{'baseline' if i == 0 else i}</td><td class='l'>{html.escape(str(d.path))}</td>"
                 f"<td class='l'>{d.created}</td></tr>")
    b.append("</table></section><section><h2>charts</h2>")
    for name, ts in _groups(r).items():
        b.append(f"<h3>{html.escape(name)}</h3><img alt='{html.escape(name)}' src='{figure_of(r, ts)}'>")
        for t in ts:
            for p, why in t.dropped:
                b.append(f"<p class='quiet'>{html.escape(t.label)}: {html.escape(str(p))} left out: {html.escape(why)}</p>")
    b.append("</section>")
    if r.uncharted:
        b.append("<section><h2>not charted</h2><table><tr><th class='l'>parameter</th><th class='l'>why</th></tr>")
        b += [f"<tr><td class='l'>{html.escape(u.parameter)}</td><td class='l'>{html.escape(u.reason)}</td></tr>" for u in r.uncharted]
        b.append("</table></section>")
    return _page(f"imm-ident trend: {r.machine}", b)


def machine_page_path(fleet_page: Path, machine: str) -> Path:
    return fleet_page.with_name(f"{fleet_page.stem}-{machine}.html")


def fleet_page(results: Sequence[MachineTrend], page: Path) -> str:
    """The fleet's page: every machine's alarms and symptoms, its alarmed charts, a link
    to its own page."""
    b = ["<h1>Trend of the fleet</h1>"]
    n = sum(len(r.alarms) for r in results)
    b.append(f"<p class='verdict {'fail' if n else 'pass'}'>{n} alarm{'s' if n != 1 else ''} on "
             f"{sum(bool(r.alarms) for r in results)} of {len(results)} machines</p>")
    b.append("<table><tr><th class='l'>machine</th><th class='l'>drive</th><th>profiles</th><th class='l'>span</th>"
             "<th>alarms</th><th class='l'>symptoms</th></tr>")
    for r in results:
        link = machine_page_path(page, r.machine).name
        span = f"{r.baseline.day} .. {r.profiles[-1].day}" if r.profiles else r.baseline.day
        b.append(f"<tr{' class=alarm' if r.alarms else ''}><td class='l'><a href='{html.escape(link)}'>{html.escape(r.machine)}</a></td>"
                 f"<td class='l'>{r.drive}</td><td>{1 + len(r.profiles)}</td><td class='l'>{span}</td><td>{len(r.alarms)}</td>"
                 f"<td class='l'>{html.escape('; '.join(s['pattern'] + ': ' + s['cause'] for s in r.symptoms)) or '&ndash;'}</td></tr>")
    b.append("</table>")
    alarms = [a for r in results for a in r.alarms]
    if alarms:
        b.append("<section><h2>alarms</h2>" + _alarm_table(alarms, with_machine=True) + "</section><section><h2>alarmed charts</h2>")
        for r in results:
            for name, ts in _groups(r).items():
                if any(t.alarm for t in ts):
                    shown = ts if ts[0].x is not None else [t for t in ts if t.alarm]
                    b.append(f"<h3>{html.escape(r.machine)}: {html.escape(name)}</h3>"
                             f"<img alt='{html.escape(name)}' src='{figure_of(r, shown)}'>")
        b.append("</section>")
    return _page("imm-ident trend: fleet", b)


def write_html(results: Sequence[MachineTrend], page: Path) -> list[Path]:
    """The fleet page at `page` and one page per machine beside it (`PAGE-MACHINE.html`)."""
    from imm_ident.profile.io import atomic_write

    page = Path(page)
    page.parent.mkdir(parents=True, exist_ok=True)
    written = []
    for r in results:
        p = machine_page_path(page, r.machine)
        atomic_write(p, machine_page(r))
        written.append(p)
    atomic_write(page, fleet_page(results, page))
    return [page] + written

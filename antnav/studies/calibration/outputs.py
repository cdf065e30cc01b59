"""What a study leaves in its folder: study.md, best.toml and figures/ (from the storage and
the saved runs, never by running anything).

Figures are drawn by Optuna's matplotlib visualisation (objective history, parameter
importance, slices) and saved through the figures' own canvas; this module never selects a
matplotlib backend.
"""

from __future__ import annotations

import io
import math
import warnings
from pathlib import Path
from typing import Any

from antnav import toml_text
from antnav.runs import provenance
from antnav.runs.results import atomic_write_bytes, atomic_write_text
from antnav.runs.sessions import cut_off, read_sessions, session_cpu_seconds
from antnav.studies.calibration.study import Study
from antnav.studies.trial_suites import place_values, world_labels

STUDY_MD = "study.md"
BEST_TOML = "best.toml"
FIGURES = "figures"


def best_tables(study: Study, params: dict[str, Any]) -> dict:
    """The values of a trial as suite-file tables: [overrides.<system>], [world_config],
    [world_params] (per world when the study's suites have several worlds),
    [controllers.<name>] params (:func:`antnav.studies.trial_suites.place_values`)."""
    systems, labels = [], []
    for template in study.suites.values():
        systems += [s for s in template.get("systems", []) if s not in systems]
        labels += [w for w in world_labels(template, study.path) if w not in labels]
    return place_values({}, study.parameters, params, systems, labels)


def write_outputs(engine) -> list[Path]:
    """study.md, best.toml (when a trial completed) and the figures; returns the paths."""
    study: Study = engine.study
    out = engine.out_dir
    stages = [engine.optuna_study(k) for k in range(len(study.stages))]
    best = engine.best()
    written = []
    if best is not None:
        header = (
            f"Best values of study {study.name!r}: trial {best['number']}, stage "
            f"{best['stage']!r}, objective {best['value']:.6g}.\n"
            "Ready for a suite file's [overrides.<system>], [world_config], [world_params]."
        )
        tables = best_tables(study, best["params"])
        atomic_write_text(out / BEST_TOML, toml_text.dumps(tables, header))
        written.append(out / BEST_TOML)
    importance = _importance(study, stages[0])
    figures = _figures(study, stages[0], out / FIGURES)
    sessions = read_sessions(out)
    text = _markdown(study, stages, best, importance, figures, sessions, engine.cache)
    atomic_write_text(out / STUDY_MD, text)
    written.append(out / STUDY_MD)
    return written + figures


def _evaluator():
    """PED-ANOVA (Optuna's, numpy only; fANOVA would need scikit-learn): how much each
    parameter's distribution differs between the best 10% of trials and all of them."""
    from optuna.importance import PedAnovaImportanceEvaluator

    return PedAnovaImportanceEvaluator()


def _importance(study: Study, ostudy) -> dict[str, float] | str:
    import optuna

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return optuna.importance.get_param_importances(ostudy, evaluator=_evaluator())
    except Exception as error:  # too few finished trials, or a constant parameter
        return f"not computed: {error}"


#: Study figures drawn by Optuna (file name -> what it shows), in the order they are written.
STUDY_FIGURES = ("history.png", "slice.png", "importance.png")


def objective_label(study: Study) -> str:
    """The y axis of the history and slice figures: what the objective is."""
    claims = " + claim terms" if study.objective.claims else ""
    return (
        f"objective = Σ w·ln²((ours + c)/(paper + c)){claims}\n"
        f"over the fitted cells, c = {_fmt(study.objective.pseudo_count)} "
        "(0: the paper's values)"
    )


def draw_study_figure(study: Study, ostudy, name: str):
    """One of STUDY_FIGURES of a stage's Optuna study (``ostudy``): Optuna's matplotlib plot,
    relabelled with the paper's symbols (:mod:`antnav.studies.symbols`) and the objective
    defined on its axis; a pyplot Figure (close it after use), None when Optuna cannot draw
    it (too few completed trials). Call inside ``matplotlib.rc_context()``: Optuna's plots
    set a style sheet."""
    import numpy as np
    import optuna.visualization.matplotlib as vis
    from matplotlib.ticker import NullFormatter
    from optuna.trial import TrialState

    from antnav.studies.symbols import parameter_symbols

    complete = ostudy.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
    if not complete or (name == "importance.png" and len(complete) < 2):
        return None
    plots = {
        "history.png": lambda: vis.plot_optimization_history(ostudy),
        "slice.png": lambda: vis.plot_slice(ostudy),
        "importance.png": lambda: vis.plot_param_importances(ostudy, evaluator=_evaluator()),
    }
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            axes = np.atleast_1d(plots[name]())
        except Exception:  # a figure Optuna cannot draw for this history is left out
            return None
    figure = axes.flat[0].figure
    symbols = parameter_symbols(study.parameters)
    objective = objective_label(study)
    if name == "history.png":
        ax = axes.flat[0]
        ax.set_title("", loc="left")  # Optuna's own title
        ax.set_title(f"{study.name}: objective of each completed trial", fontsize="medium")
        ax.set_xlabel("trial")
        ax.set_ylabel(objective, fontsize="small")
        legend = ax.get_legend()
        if legend is not None:
            for text in legend.get_texts():
                text.set_text(
                    {"Objective Value": "a trial", "Best Value": "best so far"}.get(
                        text.get_text(), text.get_text()
                    )
                )
    elif name == "importance.png":
        ax = axes.flat[0]
        ticks = ax.get_yticks()
        names = [t.get_text() for t in ax.get_yticklabels()]
        ax.set_yticks(ticks, [symbols.get(n, n) for n in names])
        ax.set_ylabel("parameter")
        ax.set_xlabel("importance for the objective (PED-ANOVA, summing to 1)")
        ax.set_title("", loc="left")  # Optuna's own title
        ax.set_title(f"{study.name}: which parameters the objective depends on")
        if ax.get_legend() is not None:
            ax.get_legend().remove()
    else:
        if axes.size > 1:  # one panel per parameter
            figure.set_size_inches(max(6.4, 3.4 * axes.size), 4.8)
        for ax in axes.flat:
            ax.set_xlabel(symbols.get(ax.get_xlabel(), ax.get_xlabel()))
            if ax.get_xscale() == "log":  # labels at decades only, so they never overlap
                ax.xaxis.set_minor_formatter(NullFormatter())
        axes.flat[0].set_ylabel(objective, fontsize="small")
        figure.suptitle(f"{study.name}: objective against each parameter")
    return figure


def _figures(study: Study, ostudy, folder: Path) -> list[Path]:
    import matplotlib
    import matplotlib.pyplot as plt

    written = []
    for name in STUDY_FIGURES:
        buffer = io.BytesIO()
        # Optuna's plots set a style sheet (ggplot): rc_context puts rcParams back.
        with matplotlib.rc_context(), warnings.catch_warnings():
            warnings.simplefilter("ignore")
            figure = draw_study_figure(study, ostudy, name)
            if figure is None:
                continue
            try:
                figure.savefig(buffer, format="png", dpi=110, bbox_inches="tight")
            except Exception:  # a figure that cannot be drawn for this history is left out
                continue
            finally:
                plt.close(figure)
        atomic_write_bytes(folder / name, buffer.getvalue())
        written.append(folder / name)
    return written


def _fmt(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:.4g}" if math.isfinite(value) else str(value)
    return str(value)


def _markdown(study, stages, best, importance, figures, sessions, cache) -> str:
    """study.md, one section after another."""
    lines = _fitted(study)
    lines += _parameters(study)
    lines += _best(study, stages, best)
    lines += _importance_section(importance)
    lines += _ranking(study, stages)
    lines += _trials(study, stages)
    lines += _cost(sessions, cache)
    if figures:
        lines += ["", "## Figures", ""]
        lines += [f"- [{p.name}](figures/{p.name})" for p in figures]
    return "\n".join(lines) + "\n"


def _fitted(study) -> list[str]:
    """The title, the search, and what is fitted and held out."""
    lines = [f"# Study {study.name}", ""]
    if study.description.strip():
        lines += [study.description.strip(), ""]
    sampler = study.search.sampler.upper() if study.search.sampler == "tpe" else "random"
    lines += [
        f"Sampler {sampler} (seed {study.seed}, {study.search.startup_trials} random start "
        f"trials), waves of {study.search.parallel} trials asked together (TPE's constant "
        "liar; the wave size shapes the sampler's sequence), their runs packed into shared "
        "lockstep batches; stages: "
        + ", ".join(
            f"{s.name} ({s.runs} runs x {s.iterations} iterations"
            + (f", best {s.top}" if s.top else ", every trial")
            + (f" to {s.max_top} while within the noise" if s.max_top else "")
            + ")"
            for s in study.stages
        )
        + ". Study file: `study.toml`; storage: `journal.log` unless --storage was given.",
        "",
        "## Fitted and held out",
        "",
        "Fitted (objective = Σ w · ln((ours + c) / (paper + c))² over cells"
        + (" + claim terms" if study.objective.claims else "")
        + f", c = {study.objective.pseudo_count}):",
        "",
        "| term | paper | weight |",
        "|---|---|---|",
    ]
    for cell in study.objective.cells:
        scale = f" (per {cell.paper_iterations} iterations)" if cell.paper_iterations else ""
        lines.append(f"| {cell.label} | {_fmt(cell.paper)}{scale} | {_fmt(cell.weight)} |")
    for claim in study.objective.claims:
        lines.append(f"| {claim.label} {claim.options or ''} | claim term | {_fmt(claim.weight)} |")
    lines += ["", "Held out (not in the objective):", ""]
    lines += [f"- {h}" for h in study.held_out] or ["- nothing named"]
    return lines


def _parameters(study) -> list[str]:
    """The parameters searched and their ranges."""
    lines: list[str] = []
    lines += ["", "## Parameters", "", "| parameter | sets | range |", "|---|---|---|"]
    for p in study.parameters:
        where = p.target + (f" {','.join(p.systems)}" if p.systems else "")
        where += f" {','.join(p.worlds)}" if p.worlds else ""
        lines.append(f"| {p.label} | {where}.{p.key} | {p.range_text()} |")
    return lines


def _best(study, stages, best) -> list[str]:
    """The best trial's values, and its terms in each stage."""
    from optuna.trial import TrialState

    lines: list[str] = []
    lines += ["", "## Best", ""]
    if best is None:
        lines += ["No trial has completed yet."]
    else:
        lines += [
            f"Trial {best['number']}, stage {best['stage']}: objective **{best['value']:.6g}**. "
            "Values (also in `best.toml`):",
            "",
            "| parameter | value |",
            "|---|---|",
        ]
        lines += [f"| {k} | {_fmt(v)} |" for k, v in best["params"].items()]
        for stage, ostudy in zip(study.stages, stages, strict=True):
            match = [
                t
                for t in ostudy.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
                if int(t.user_attrs.get("from_trial", t.number)) == best["number"]
            ]
            if not match:
                continue
            trial = match[0]
            lines += [
                "",
                f"Stage {stage.name}, trial {best['number']}: ours against the paper (ours "
                "scaled to the paper's run length where the cell gives it)",
                "",
                "| term | ours | paper | term value |",
                "|---|---|---|---|",
            ]
            means, terms = trial.user_attrs.get("means", {}), trial.user_attrs.get("terms", {})
            papers = {c.label: c.paper for c in study.objective.cells}
            for label, term in terms.items():
                ours = _fmt(means[label]) if label in means else ""
                paper = _fmt(papers[label]) if label in papers else ""
                lines.append(f"| {label} | {ours} | {paper} | {term:.4g} |")
    return lines


def _importance_section(importance) -> list[str]:
    """PED-ANOVA importance, or why there is none."""
    lines: list[str] = []
    lines += ["", "## Parameter importance", ""]
    if isinstance(importance, dict):
        lines += ["PED-ANOVA importance over the first stage's completed trials:", ""]
        lines += ["| parameter | importance |", "|---|---|"]
        lines += [f"| {k} | {v:.3f} |" for k, v in importance.items()]
    else:
        lines += [importance]
    return lines


def _ranking(study, stages) -> list[str]:
    """Each stage's ranking with the objective's bootstrap noise, and who went on."""
    import numpy as np
    from optuna.trial import TrialState

    from antnav.studies.noise import ranked, stage_cut

    if study.noise.draws <= 0:
        return []
    level = f"{100 * study.noise.level:g}%"
    lines = [
        "",
        "## Ranking and noise",
        "",
        f"Noise: the objective on {study.noise.draws} bootstrap resamples of each trial's own "
        "runs (seed-paired: the same run indices for every system of a suite), its sd and "
        f"{level} interval. A later stage's cut moves down while Δ ≤ √(sd_k² + sd_(k+1)²).",
    ]
    for index, (stage, ostudy) in enumerate(zip(study.stages, stages, strict=True)):
        complete = ostudy.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))
        ranking = ranked(complete)
        sds = [t.user_attrs["noise"]["sd"] for t in ranking if "noise" in t.user_attrs]
        lines += ["", f"### Stage {stage.name}", ""]
        if not ranking:
            lines += ["No trial has completed yet."]
            continue
        if sds:
            lines += [
                f"Noise over {len(sds)} trials: median sd {np.median(sds):.3g} "
                f"(range {min(sds):.3g}–{max(sds):.3g}).",
                "",
            ]
        after = study.stages[index + 1] if index + 1 < len(study.stages) else None
        cut = None
        if after is not None:
            cut = stage_cut(ranking, after)
            word = {True: "clear of the noise", False: "within the noise", None: "no noise"}
            lines += [
                f"Promoted to {after.name}: the best {cut.promoted} (cut {word[cut.clear]}).",
                "",
            ]
        lines += [f"| rank | trial | objective | sd | {level} interval |", "|---|---|---|---|---|"]
        for rank, t in enumerate(ranking[:20], start=1):
            number = int(t.user_attrs.get("from_trial", t.number))
            noise = t.user_attrs.get("noise")
            sd = f"{noise['sd']:.3g}" if noise else ""
            interval = f"[{noise['lo']:.3g}, {noise['hi']:.3g}]" if noise else ""
            mark = " ⟶" if cut is not None and rank <= cut.promoted else ""
            lines.append(f"| {rank}{mark} | {number} | {t.value:.4g} | {sd} | {interval} |")
        if len(ranking) > 20:
            lines.append(f"| … | {len(ranking) - 20} more | | | |")
    return lines


def _trials(study, stages) -> list[str]:
    """Every trial of every stage: state, objective, values."""
    from optuna.trial import TrialState

    lines: list[str] = []
    labels = [p.label for p in study.parameters]
    for stage, ostudy in zip(study.stages, stages, strict=True):
        trials = ostudy.get_trials(deepcopy=False)
        lines += ["", f"## Trials, stage {stage.name} ({len(trials)})", ""]
        if not trials:
            lines += ["None yet."]
            continue
        lines += ["| trial | state | objective | " + " | ".join(labels) + " |"]
        lines += ["|---" * (3 + len(labels)) + "|"]
        for t in sorted(trials, key=lambda t: int(t.user_attrs.get("from_trial", t.number))):
            number = int(t.user_attrs.get("from_trial", t.number))
            value = _fmt(t.value) if t.value is not None else ""
            if t.state == TrialState.PRUNED and t.intermediate_values:
                value = f"> {_fmt(max(t.intermediate_values.values()))}"
            params = " | ".join(_fmt(t.params.get(label, "")) for label in labels)
            lines.append(f"| {number} | {t.state.name.lower()} | {value} | {params} |")
    return lines


def _cost(sessions, cache) -> list[str]:
    """CPU and wall time, trials and runs, over all sessions."""
    lines: list[str] = []
    wall = sum(s["wall_seconds"] for s in sessions)
    finished = sum(s["trials_finished"] + s.get("trials_confirmed", 0) for s in sessions)
    iterations = sum(s["robot_iterations"] for s in sessions)
    computed = sum(s["runs_computed"] for s in sessions)
    reused = sum(s["runs_reused"] for s in sessions)
    cut = cut_off(sessions)
    cpu = sum(session_cpu_seconds(s) for s in sessions)
    worker = cache.worker_seconds()
    lines += [
        "",
        "## Cost",
        "",
        f"- CPU time spent (this process and its workers, all sessions): {cpu / 3600:.3f} "
        f"CPU-hours ({cpu:.0f} s).",
        f"- Worker time of every run in the cache (batch wall time, its CPU time on idle "
        f"cores): {worker / 3600:.3f} h ({worker:.0f} s).",
        f"- {len(sessions)} sessions, {wall / 3600:.3f} h of wall time; {finished} trials "
        f"evaluated: {finished / max(wall, 1e-9) * 3600:.1f} trials/hour.",
        f"- Runs computed {computed}, read back from the cache {reused}; "
        f"{iterations / max(wall, 1e-9):.0f} robot-iterations/s over the sessions' wall time.",
    ]
    if cut:
        lines.append(
            f"- {cut} of the sessions cut off before their end (a kill): counted to "
            "their last progress line (after a wave of trials or a stage); the batches "
            "running at the kill are not counted."
        )
    lines += ["", *provenance.section_lines([s.get("provenance") for s in sessions], "sessions")]
    return lines

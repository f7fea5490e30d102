//! The scenario panel: every field with its value, unit and range, the inline error of a rejected
//! edit, what the dive and the derived values are, and how to change the focused field.

use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Paragraph, Wrap};
use ratatui::Frame;
use splashlab_api::Geometry;
use splashlab_coach::dive::EntryOrientation;

use super::theme::Theme;
use crate::tui::full_run::FullRun;
use crate::tui::state::{Field, Tab, TuiState};

/// Width of the scenario panel.
pub const WIDTH: u16 = 36;
/// Columns of a field's label and of its value (the range follows).
const LABEL_W: usize = 11;
const VALUE_W: usize = 13;

/// A step as the hint shows it: "1°", "0.1 m/s".
fn step_text(v: f64, unit: &str) -> String {
    let n = format!("{v}");
    match unit {
        "" => n,
        "°" => format!("{n}°"),
        u => format!("{n} {u}"),
    }
}

/// Rows `lines` take wrapped to the panel's width.
fn rows(lines: &[Line]) -> usize {
    let inner = usize::from(WIDTH - 2);
    lines.iter().map(|l| l.width().div_ceil(inner).max(1)).sum()
}

/// Rows the panel needs for everything (its lines wrapped to the panel's width, and the border).
pub fn height(state: &TuiState, theme: &Theme) -> u16 {
    let all: Vec<Line> = lines(state, theme, usize::MAX);
    rows(&all) as u16 + 2
}

pub fn draw(frame: &mut Frame, area: Rect, state: &TuiState, theme: &Theme) {
    let inside = usize::from(area.height.saturating_sub(2));
    frame.render_widget(
        Paragraph::new(lines(state, theme, inside))
            .wrap(Wrap { trim: false })
            .block(Block::bordered().title(" Scenario ")),
        area,
    );
}

/// The panel's lines for `max_rows` rows: every field, its error and the hint always; below them
/// the notes (the nose, the dive, what the pattern is…) by importance, those that do not fit left
/// out (at 80×24 a dive's name pushes out the least important ones).
fn lines<'a>(state: &TuiState, theme: &Theme, max_rows: usize) -> Vec<Line<'a>> {
    let mut lines = field_lines(state, theme);
    let mut budget = max_rows.saturating_sub(rows(&lines));
    let notes = notes(state, theme);
    let mut keep = vec![false; notes.len()];
    let mut by_rank: Vec<usize> = (0..notes.len()).collect();
    by_rank.sort_by_key(|&i| notes[i].0);
    for i in by_rank {
        let need = rows(std::slice::from_ref(&notes[i].1));
        if need <= budget {
            budget -= need;
            keep[i] = true;
        }
    }
    lines.extend(
        notes
            .into_iter()
            .zip(keep)
            .filter(|(_, k)| *k)
            .map(|((_, l), _)| l),
    );
    lines
}

/// Each field's row (its error under it) and the focused field's hint.
fn field_lines<'a>(state: &TuiState, theme: &Theme) -> Vec<Line<'a>> {
    let mut lines: Vec<Line> = Vec::new();
    for (i, field) in Field::ALL.iter().copied().enumerate() {
        let focused = i == state.focus;
        let editing = focused && state.edit.is_some();
        let mut value = match (&state.edit, editing) {
            (Some(text), true) => format!("{text}▏"),
            _ => state.value_text(field),
        };
        let unit =
            if field == Field::Mass && state.scenario.scenario().geometry() == Geometry::Planar {
                "kg/m"
            } else {
                field.unit()
            };
        if !unit.is_empty() {
            value = format!("{value} {unit}");
        }
        let range = if field.range().is_some() {
            field.range_text(state.solvers.len())
        } else if focused {
            "◂ ▸".to_string()
        } else {
            String::new()
        };
        let marker = if focused { "▶ " } else { "  " };
        // A label longer than its column takes room from the value's, so the ranges stay aligned.
        let label = field.label();
        let label_w = (Span::raw(label).width() + 1).max(LABEL_W);
        let value_w = (LABEL_W + VALUE_W).saturating_sub(label_w);
        let text = format!("{marker}{label:<label_w$}{value:<value_w$}{range}");
        let style = if focused {
            theme.focus()
        } else {
            Style::default()
        };
        lines.push(Line::styled(text, style));
        if let Some((f, e)) = &state.field_error {
            if *f == field {
                lines.push(Line::styled(format!("  ✗ {e}"), theme.error()));
            }
        }
    }
    let field = state.focused();
    let hint = match (state.edit.is_some(), field.range()) {
        (true, _) => "typing: Enter sets · Tab sets, next view · Esc drops".to_string(),
        (false, Some(r)) => format!(
            "←→ ±{}, ⇧ ±{} · {}",
            step_text(r.step, field.unit()),
            step_text(r.big_step, field.unit()),
            if state.tab == Tab::Log {
                "= types"
            } else {
                "0-9 type"
            }
        ),
        (false, None) => match (field, state.full_run()) {
            // Enter does less with a batch solver: say what, before it is pressed.
            (Field::Solver, FullRun::Shown { resolution }) => format!(
                "←→ choose · batch solver: Enter solves this scenario only, {} resolution",
                resolution.name()
            ),
            _ => "←→ choose".to_string(),
        },
    };
    lines.push(Line::styled(hint, theme.dim()));
    lines
}

/// What the nose is, in one line: the pattern's ("nose flat's: L 40 mm · c 39.9 mm") or custom
/// (an angle typed that is no pattern's nose: the wall kept).
pub fn nose_text(state: &TuiState) -> String {
    let s = &state.scenario;
    let (l, beta) = (
        s.scenario().wall_length_m(),
        s.scenario().deadrise().radians(),
    );
    let sizes = format!("L {} · c {}", mm(l), mm(l * beta.cos()));
    match s.pattern() {
        Some(p) if s.nose_is_the_patterns() => format!("nose {p}'s: {sizes}"),
        _ => format!("nose custom: {sizes}"),
    }
}

/// Millimetres to one decimal, the decimal dropped when it is zero: "40 mm", "39.9 mm".
fn mm(m: f64) -> String {
    let v = (m * 1e4).round() / 10.0;
    format!("{v} mm")
}

/// The notes under the fields, each with its rank (0 first kept) in panel order.
fn notes<'a>(state: &TuiState, theme: &Theme) -> Vec<(u8, Line<'a>)> {
    let s = &state.scenario;
    let mut notes = vec![(5, Line::raw(""))];
    if let Some(d) = &state.dive {
        let mut t = format!("dive {}: {}", d.code(), d.description());
        if d.entry() == EntryOrientation::FeetFirst {
            t.push_str(", feet-first: no hand advice");
        } else if state.dive_omega_overridden {
            t.push_str(", ω set by hand");
        }
        notes.push((1, Line::styled(t, theme.dim())));
    }
    notes.push((
        4,
        Line::styled("β deadrise: hand angle to water", theme.dim()),
    ));
    if let Some(p) = s.pattern() {
        notes.push((
            3,
            Line::styled(format!("{p}: {}", p.description()), theme.dim()),
        ));
    }
    notes.push((0, Line::styled(nose_text(state), theme.dim())));
    notes.push((
        2,
        Line::styled(
            format!(
                "R {} m · I {:.1} kg·m²",
                s.hand_distance_m(),
                s.inertia_kg_m2(),
            ),
            theme.dim(),
        ),
    ));
    notes
}

//! The Entry view: the body (cone or wedge section) and the free surface at the end of the entry
//! stage, or at a snapshot chosen with `[` `]` Home End (playback), with a millimetre scale, and the
//! velocity and force over the entry stage.

use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::Color;
use ratatui::symbols::Marker;
use ratatui::text::Line;
use ratatui::widgets::canvas::{Canvas, Line as CanvasLine, Points};
use ratatui::widgets::{Block, Paragraph, Sparkline};
use ratatui::Frame;
use splashlab_api::Geometry;

use super::super::theme::{force_text, Theme};
use crate::tui::playback;
use crate::tui::state::TuiState;

pub fn draw(frame: &mut Frame, area: Rect, state: &TuiState, theme: &Theme) {
    // The model's limit between the drawing (the splash) and the force history.
    let warn_h = super::validity::rows(state, area.width);
    let [drawing, warning, sparks] = Layout::vertical([
        Constraint::Min(8),
        Constraint::Length(warn_h),
        Constraint::Length(4),
    ])
    .areas(area);
    canvas(frame, drawing, state, theme);
    super::validity::draw(frame, warning, state, theme);
    histories(frame, sparks, state, theme, false);
}

/// The drawing's scale: mm of a tick label.
fn mm(v: f64) -> String {
    let mm = v * 1e3;
    if mm.abs() >= 10.0 {
        format!("{mm:.0} mm")
    } else {
        format!("{mm:.1} mm")
    }
}

/// The body and the free surface at the chosen instant (the end of the entry stage unless a
/// snapshot was chosen with `[` `]`), the report's other instants dotted, with the drawing's
/// vertical exaggeration and a millimetre scale on both axes. The scale holds every instant, so
/// that stepping through them moves the surface and the body, never the axes.
pub fn canvas(frame: &mut Frame, area: Rect, state: &TuiState, theme: &Theme) {
    let Some((solver, r)) = state.shown_report() else {
        frame.render_widget(
            Paragraph::new("no result").block(Block::bordered().title(" Entry ")),
            area,
        );
        return;
    };
    let s = &state.scenario;
    let (l, beta) = (
        s.scenario().wall_length_m(),
        s.scenario().deadrise().radians(),
    );
    let moments = playback::moments(r);
    let chosen = state.playback_index().min(moments.len() - 1);
    let shown = moments[chosen];
    let zeta_end = r.final_state().map(|h| h.penetration_m).unwrap_or(0.0);
    let c_end = r
        .final_state()
        .map(|h| h.wetted_half_width_m)
        .unwrap_or(0.0);
    let half_w = 1.6 * (l * beta.cos()).max(c_end).max(1e-6);
    let (zeta_min, zeta_max) = moments
        .iter()
        .map(|m| m.penetration_m)
        .fold((zeta_end, zeta_end), |(lo, hi), z| (lo.min(z), hi.max(z)));
    let surf_max = moments
        .iter()
        .flat_map(|m| m.free_surface)
        .map(|p| p.z_m)
        .fold(0.0f64, f64::max);
    let y_hi = (-zeta_min + l * beta.sin()).max(surf_max).max(1e-6) * 1.3;
    let y_lo = (-zeta_max).min(-1e-6) * 1.3;
    // Vertical exaggeration of the drawing (cells are about twice as tall as wide).
    let inner_w = area.width.saturating_sub(2).max(1) as f64;
    let inner_h = area.height.saturating_sub(2).max(1) as f64;
    let exaggeration = (2.0 * half_w / inner_w) / ((y_hi - y_lo) / (2.0 * inner_h));
    let zeta = shown.penetration_m;
    let top_body = -zeta + l * beta.sin();
    let surface = mirrored(shown.free_surface, half_w);
    // The other instants' dots thin out as there are more of them (a time-domain run has a
    // dozen), so that the chosen surface's line stays the one that reads without colour.
    let dot_step = 2 * moments.len().saturating_sub(1).div_ceil(4).max(1);
    let others: Vec<Vec<(f64, f64)>> = moments
        .iter()
        .enumerate()
        .filter(|(i, _)| *i != chosen)
        .map(|(_, m)| {
            mirrored(m.free_surface, half_w)
                .into_iter()
                .step_by(dot_step)
                .collect()
        })
        .collect();
    let (body_c, surf_c, snap_c) = (
        theme.color(Color::Yellow),
        theme.color(Color::Cyan),
        theme.color(Color::Blue),
    );
    let t_ms = r.entry_duration_s * 1e3;
    // The title carries what must stay at 80 columns: the exaggeration first.
    let title = format!(
        " Entry ({solver}) · heights ×{:.0} · {t_ms:.2} ms · nose depth ζ {:.1} mm ",
        exaggeration.max(1.0),
        zeta_end * 1e3
    );
    // The dotted curves' legend: nothing is told by the dots alone.
    let others_note = if others.is_empty() {
        String::new()
    } else {
        "··· other times".to_string()
    };
    let (top_label, bottom_label, width_label) = (
        format!("↑{}", mm(y_hi)),
        format!("↓{}", mm(-y_lo)),
        format!("↔ {} across", mm(2.0 * half_w)),
    );
    let mut block = Block::bordered().title(title);
    if let Some(label) = moment_label(&shown, chosen, moments.len(), area.width) {
        block = block.title_bottom(Line::from(label).right_aligned());
    }
    let canvas = Canvas::default()
        .block(block)
        .marker(Marker::Braille)
        .x_bounds([-half_w, half_w])
        .y_bounds([y_lo, y_hi])
        .paint(move |ctx| {
            for sn in &others {
                ctx.draw(&Points {
                    coords: sn,
                    color: snap_c,
                });
            }
            for w in surface.windows(2) {
                if (w[0].0 < 0.0) == (w[1].0 < 0.0) {
                    ctx.draw(&CanvasLine::new(w[0].0, w[0].1, w[1].0, w[1].1, surf_c));
                }
            }
            // The body: two walls from the nose tip at depth ζ.
            for side in [-1.0, 1.0] {
                ctx.draw(&CanvasLine::new(
                    0.0,
                    -zeta,
                    side * l * beta.cos(),
                    top_body,
                    body_c,
                ));
            }
            ctx.print(-half_w * 0.97, y_hi * 0.92, Line::from(top_label.clone()));
            ctx.print(-half_w * 0.97, y_lo * 0.9, Line::from(bottom_label.clone()));
            ctx.print(half_w * 0.2, y_lo * 0.9, Line::from(width_label.clone()));
            ctx.print(-half_w * 0.97, 0.0, Line::from("~ water"));
            ctx.print(0.05 * half_w, -zeta, Line::from("◄ hands"));
            if !others_note.is_empty() {
                ctx.print(half_w * 0.25, y_hi * 0.92, Line::from(others_note.clone()));
            }
        });
    frame.render_widget(canvas, area);
}

/// Milliseconds (of time or depth) to the decimals that show a change between snapshots.
fn ms_mm(v: f64) -> String {
    if v.abs() >= 1.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.2}")
    }
}

/// The drawn instant under the drawing ("t = 1.23 ms · ζ = 4.5 mm · snapshot 3/11"), the longest
/// form that fits a drawing `width` columns wide; none when the report has the end alone.
fn moment_label(m: &playback::Moment, index: usize, count: usize, width: u16) -> Option<String> {
    if count < 2 {
        return None;
    }
    let (t, z) = (format!("{:.2}", m.t_s * 1e3), ms_mm(m.penetration_m * 1e3));
    let n = index + 1;
    let which = match (m.snapshot, m.end) {
        (true, true) => format!("snapshot {n}/{count} (end)"),
        (true, false) => format!("snapshot {n}/{count}"),
        (false, _) => format!("end {n}/{count}"),
    };
    let short = if m.snapshot {
        format!("snapshot {n}/{count}")
    } else {
        which.clone()
    };
    [
        format!("t = {t} ms · ζ = {z} mm · {which} · [ ] time"),
        format!("t = {t} ms · ζ = {z} mm · {which}"),
        format!("t = {t} ms · ζ = {z} mm · {short}"),
        format!("t {t} ms · ζ {z} mm · {short}"),
        format!("t {t} ms · ζ {z} mm · {n}/{count}"),
    ]
    .into_iter()
    .flat_map(|l| [format!(" {l} "), l])
    .find(|l| Line::from(l.as_str()).width() + 2 <= usize::from(width))
}

/// The profile on both sides of the axis, within |r| ≤ `half_w`, ordered left to right.
fn mirrored(points: &[splashlab_api::SurfacePoint], half_w: f64) -> Vec<(f64, f64)> {
    let right: Vec<(f64, f64)> = points
        .iter()
        .filter(|p| p.r_m <= half_w)
        .map(|p| (p.r_m, p.z_m))
        .collect();
    let mut all: Vec<(f64, f64)> = right.iter().rev().map(|(r, z)| (-r, *z)).collect();
    all.extend(right);
    all
}

/// Velocity and force over the entry stage.
pub fn histories(frame: &mut Frame, area: Rect, state: &TuiState, theme: &Theme, stacked: bool) {
    let Some((_, r)) = state.shown_report() else {
        return;
    };
    let [a, b] = if stacked {
        Layout::vertical([Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)]).areas(area)
    } else {
        Layout::horizontal([Constraint::Ratio(1, 2), Constraint::Ratio(1, 2)]).areas(area)
    };
    let v: Vec<f64> = r.history.iter().map(|h| h.velocity_m_s).collect();
    let f: Vec<f64> = r.history.iter().map(|h| h.force_n).collect();
    let (v0, v1) = (
        v.first().copied().unwrap_or(0.0),
        v.last().copied().unwrap_or(0.0),
    );
    let f_peak = f.iter().copied().fold(0.0f64, f64::max);
    let unit = if state.scenario.scenario().geometry() == Geometry::Planar {
        "N/m"
    } else {
        "N"
    };
    let v_title = format!(" speed {v0:.1}→{v1:.1} m/s ");
    let f_title = format!(" peak force {} ", force_text(f_peak, unit));
    let v_min = v.iter().copied().fold(f64::INFINITY, f64::min);
    // The sheet the hands throw off their edge, where the solver reports one: under the speed,
    // which sets it, as long a label as the box takes.
    let values = &r.diagnostics.values;
    let sheet = match (values.get("sheet_speed_m_s"), values.get("sheet_angle_deg")) {
        (Some(u), Some(deg)) => [
            format!(" edge sheet {u:.0} m/s at {deg:.0}° up "),
            format!(" sheet {u:.0} m/s at {deg:.0}° up "),
            format!(" sheet {u:.0} m/s, {deg:.0}° up "),
            format!(" sheet {u:.0} m/s "),
            format!("sheet {u:.0} m/s"),
        ]
        .into_iter()
        .find(|l| Line::from(l.as_str()).width() + 2 <= usize::from(a.width)),
        _ => None,
    };
    for (data, title, bottom, lo, rect, color) in [
        (&v, v_title, sheet, v_min, a, Color::Green),
        (&f, f_title, None, 0.0, b, Color::Red),
    ] {
        let width = rect.width.saturating_sub(2) as usize;
        let bars = resample(data, width, lo);
        let mut block = Block::bordered().title(title);
        if let Some(text) = bottom {
            block = block.title_bottom(text);
        }
        frame.render_widget(
            Sparkline::default()
                .block(block)
                .style(theme.fg(color))
                .max(1000)
                .data(bars),
            rect,
        );
    }
}

/// `width` bars, 0–1000, of `data` above `lo` (nearest sample).
fn resample(data: &[f64], width: usize, lo: f64) -> Vec<u64> {
    if data.is_empty() || width == 0 {
        return vec![];
    }
    let hi = data.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let span = hi - lo;
    (0..width)
        .map(|i| {
            let j = if width == 1 {
                0
            } else {
                i * (data.len() - 1) / (width - 1)
            };
            if span > 0.0 {
                // A floor of 1 keeps a bar visible where the value sits at the bottom.
                (((data[j] - lo) / span) * 1000.0)
                    .round()
                    .clamp(1.0, 1000.0) as u64
            } else {
                500
            }
        })
        .collect()
}

//! Snapshot playback in the Entry view: the instants of a report that the view can draw (its
//! snapshots and the end of the entry) and the steps between them. Plain data: the state keeps the
//! chosen instant, `update` steps it, the view draws it.

use splashlab_api::{SplashReport, SurfacePoint};

/// One instant of the entry that the Entry view can draw.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moment<'a> {
    /// Time since first contact, s.
    pub t_s: f64,
    /// ζ, the nose's depth below the undisturbed surface, m.
    pub penetration_m: f64,
    pub free_surface: &'a [SurfacePoint],
    /// One of the report's snapshots (the end of the entry may be one, or not).
    pub snapshot: bool,
    /// The end of the entry: the report's final state and free surface.
    pub end: bool,
}

/// The instants of `report` in time order: its snapshots, then the end of the entry. A last
/// snapshot at the end is the end (drawn with the report's final surface, as without playback); a
/// report without snapshots has the end alone.
pub fn moments(report: &SplashReport) -> Vec<Moment<'_>> {
    let (end_t, end_zeta) = report
        .final_state()
        .map(|h| (h.t_s, h.penetration_m))
        .unwrap_or((report.entry_duration_s, 0.0));
    let end = Moment {
        t_s: end_t,
        penetration_m: end_zeta,
        free_surface: &report.free_surface,
        snapshot: false,
        end: true,
    };
    let mut all: Vec<Moment> = report
        .snapshots
        .iter()
        .map(|s| Moment {
            t_s: s.t_s,
            penetration_m: s.penetration_m,
            free_surface: &s.free_surface,
            snapshot: true,
            end: false,
        })
        .collect();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-6 * a.abs().max(b.abs()).max(1e-12);
    match all.last_mut() {
        Some(last) if close(last.t_s, end_t) && close(last.penetration_m, end_zeta) => {
            *last = Moment {
                snapshot: true,
                ..end
            };
        }
        _ => all.push(end),
    }
    all
}

/// A playback key.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Step {
    Back,
    Forward,
    First,
    Last,
}

/// The instant chosen in the Entry view, for the report it was chosen for.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Playback {
    /// Which report: `TuiState::shown_report_id` when it was chosen. Another report shown (a
    /// full run finished, the preview replaced) is drawn at its end.
    pub report: String,
    /// Index into [`moments`]; never the last (the end is `None` in the state).
    pub index: usize,
}

/// The index after `step` from `index` among `count` instants, clamped at the first and last.
pub fn step(index: usize, count: usize, step: Step) -> usize {
    let last = count.saturating_sub(1);
    match step {
        Step::Back => index.saturating_sub(1),
        Step::Forward => (index + 1).min(last),
        Step::First => 0,
        Step::Last => last,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use splashlab_api::{Diagnostics, HistoryPoint, Snapshot};

    fn report(snapshot_times_ms: &[f64], end_ms: f64) -> SplashReport {
        let point = |t_ms: f64| HistoryPoint {
            t_s: t_ms * 1e-3,
            penetration_m: t_ms * 1e-3,
            velocity_m_s: 1.0,
            force_n: 1.0,
            wetted_half_width_m: 1e-3,
        };
        let surface = vec![SurfacePoint { r_m: 0.0, z_m: 0.0 }];
        SplashReport {
            solver: "test".into(),
            splash_height_m: 0.0,
            jet_apex_m: 0.0,
            splash_volume: 0.0,
            entry_duration_s: end_ms * 1e-3,
            history: vec![point(0.0), point(end_ms)],
            free_surface: surface.clone(),
            body_pressure: vec![],
            snapshots: snapshot_times_ms
                .iter()
                .map(|t| Snapshot {
                    t_s: t * 1e-3,
                    penetration_m: t * 1e-3,
                    free_surface: surface.clone(),
                })
                .collect(),
            diagnostics: Diagnostics::default(),
        }
    }

    #[test]
    fn a_last_snapshot_at_the_end_is_the_end_and_an_earlier_one_is_not() {
        let r = report(&[1.0, 2.0, 3.0], 3.0);
        let at_end = moments(&r);
        assert_eq!(at_end.len(), 3);
        assert!(at_end[2].end && at_end[2].snapshot);
        assert!(at_end[..2].iter().all(|m| !m.end && m.snapshot));
        let r = report(&[1.0, 2.0], 3.0);
        let before_end = moments(&r);
        assert_eq!(before_end.len(), 3);
        assert!(before_end[2].end && !before_end[2].snapshot);
        assert_eq!(before_end[2].t_s, 3e-3);
        let r = report(&[], 3.0);
        let none = moments(&r);
        assert_eq!(none.len(), 1);
        assert!(none[0].end);
    }

    #[test]
    fn steps_clamp_at_both_ends() {
        assert_eq!(step(0, 5, Step::Back), 0);
        assert_eq!(step(4, 5, Step::Forward), 4);
        assert_eq!(step(2, 5, Step::Back), 1);
        assert_eq!(step(2, 5, Step::Forward), 3);
        assert_eq!(step(2, 5, Step::First), 0);
        assert_eq!(step(2, 5, Step::Last), 4);
        assert_eq!(step(0, 1, Step::Forward), 0);
        assert_eq!(step(0, 0, Step::Last), 0);
    }
}

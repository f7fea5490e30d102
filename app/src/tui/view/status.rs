//! The bottom of the screen: the message area (the last message, wrapped to the full width, so a
//! written file's whole path shows), the status line (the full solver about the scenario on
//! screen, or the prompt being typed) and the keys of the current tab and mode.

use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Color, Modifier, Style};
use ratatui::text::{Line, Span};
use ratatui::widgets::{Gauge, Paragraph};
use ratatui::Frame;

use super::theme::{wrap, Theme};
use crate::tui::state::{Mode, Status, Tab, TuiState};

/// At most this many rows of message (a long path at 80 columns takes two or three).
const MAX_NOTICE_ROWS: usize = 4;

/// The message wrapped to the screen's width (no rows when there is none).
pub fn notice_lines(state: &TuiState, width: u16) -> Vec<String> {
    let Some(n) = &state.notice else {
        return vec![];
    };
    let mark = if n.error { "✗ " } else { "» " };
    let mut lines = wrap(&format!("{mark}{}", n.text), usize::from(width));
    lines.truncate(MAX_NOTICE_ROWS);
    lines
}

pub fn message(frame: &mut Frame, area: Rect, state: &TuiState, lines: Vec<String>, theme: &Theme) {
    let style = match &state.notice {
        Some(n) if n.error => theme.error(),
        _ => Style::default(),
    };
    let lines: Vec<Line> = lines.into_iter().map(|l| Line::styled(l, style)).collect();
    frame.render_widget(Paragraph::new(lines), area);
}

/// The full solver's state, or the prompt when one is open.
pub fn status_line(frame: &mut Frame, area: Rect, state: &TuiState, theme: &Theme) {
    if let Mode::Prompt { kind, input } = &state.mode {
        let question = format!("{}: ", kind.question());
        let room = usize::from(area.width)
            .saturating_sub(Span::raw(question.as_str()).width() + 2)
            .max(8);
        // The end of a long path is what is being typed: keep it in view.
        let chars: Vec<char> = input.chars().collect();
        let shown: String = if chars.len() > room {
            let tail: String = chars[chars.len() - (room - 1)..].iter().collect();
            format!("…{tail}")
        } else {
            input.clone()
        };
        frame.render_widget(
            Paragraph::new(Line::from(vec![
                Span::styled(question, theme.bold()),
                // A suggestion in reverse video: typing replaces it.
                if state.prompt_fresh && !shown.is_empty() {
                    Span::styled(shown, theme.focus())
                } else {
                    Span::raw(shown)
                },
                Span::raw("▏"),
            ])),
            area,
        );
        return;
    }
    let status = state.status();
    if let Status::Running { fraction, .. } = &status {
        let [left, _] =
            Layout::horizontal([Constraint::Length(64), Constraint::Min(0)]).areas(area);
        let gauge_style = if theme.mono {
            Style::default().add_modifier(Modifier::REVERSED)
        } else {
            Style::default().fg(Color::Green).bg(Color::Black)
        };
        frame.render_widget(
            Gauge::default()
                .gauge_style(gauge_style)
                .ratio(fraction.clamp(0.0, 1.0))
                .label(status.text()),
            left,
        );
        return;
    }
    let style = match &status {
        Status::Done { .. } => theme.fg(Color::Green),
        Status::Failed { .. } => theme.error(),
        _ => Style::default(),
    };
    frame.render_widget(Paragraph::new(Line::styled(status.text(), style)), area);
}

/// The keys that work now: they change with the tab and the mode.
pub fn hints(state: &TuiState, width: u16) -> &'static str {
    let wide = width >= 120;
    match &state.mode {
        Mode::Help => "Esc, ? or Enter close the help · q quit",
        Mode::Prompt { .. } => {
            "Enter ok · Esc cancel · typing replaces, Backspace edits · Ctrl-U clear · ~ home"
        }
        Mode::Normal if state.edit.is_some() => {
            "0-9 . type · Enter set · Tab set, next view · ↑↓ set, move · Esc drop"
        }
        Mode::Normal if state.tab == Tab::Log => {
            if wide {
                "1 rip  2 small  3 medium  4 large  a athlete  d dive  u undo  = type a value  ↑↓ field  ←→ value  Tab view  ? help  q quit"
            } else {
                "1 rip 2 small 3 medium 4 large · a athlete d dive u undo · = type · ?help q quit"
            }
        }
        // The playback keys work in the Entry view only; Table 1 (t) changes the chart there is
        // not, so it gives them its place.
        Mode::Normal if state.tab == Tab::Entry => {
            if wide {
                "↑↓ field  ←→ value  0-9 type  Enter solve  [ ] time  Home End first/end  Tab view  e csv  s save  o open  ? help  q quit"
            } else {
                "↑↓ field ←→ value Enter solve [ ] time Home End first/end Tab view ?help q quit"
            }
        }
        Mode::Normal => {
            if wide {
                "↑↓ field  ←→ value  0-9 type  Enter solve  t Table 1  Tab view  PgDn scroll  e csv  s save  o open  ? help  q quit"
            } else {
                "↑↓ field ←→ value Enter solve t Table1 Tab view e csv s save o open ?help q quit"
            }
        }
    }
}

pub fn key_hints(frame: &mut Frame, area: Rect, state: &TuiState, theme: &Theme) {
    frame.render_widget(
        Paragraph::new(Line::styled(hints(state, area.width), theme.dim())),
        area,
    );
}

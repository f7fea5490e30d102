//! State to widgets. Pure: reads [`TuiState`], draws into the frame, changes nothing.
//!
//! The screen: a header with the views, the scenario panel ([`panel`]) beside the view of the tab
//! ([`tabs`]), the message area and the status line with the keys of the current mode
//! ([`status`]), and the help box.
//!
//! Nothing is told by colour alone: the focus is a `▶` marker and reverse video, series have their
//! own marker characters named in the legend, errors start with `✗`, the gauge prints its percent.
//! With NO_COLOR every colour is dropped and the screen reads the same.

pub mod panel;
pub mod status;
pub mod tabs;
pub mod theme;

use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::style::{Modifier, Style};
use ratatui::text::{Line, Span, Text};
use ratatui::widgets::{Block, Clear, Paragraph, Wrap};
use ratatui::Frame;

use super::state::{Mode, Tab, TuiState, MIN_HEIGHT, MIN_WIDTH};
use theme::Theme;

/// Draws the whole screen.
pub fn view(frame: &mut Frame, state: &TuiState) {
    let area = frame.area();
    let theme = Theme {
        mono: state.monochrome,
    };
    if area.width < MIN_WIDTH || area.height < MIN_HEIGHT {
        too_small(frame, area);
        return;
    }
    let notice = status::notice_lines(state, area.width);
    let [header, body, message, status, keys] = Layout::vertical([
        Constraint::Length(1),
        Constraint::Min(0),
        Constraint::Length(notice.len() as u16),
        Constraint::Length(1),
        Constraint::Length(1),
    ])
    .areas(area);
    header_line(frame, header, state, &theme);
    let [left, right] =
        Layout::horizontal([Constraint::Length(panel::WIDTH), Constraint::Min(0)]).areas(body);
    // On a tall terminal the rows under the panel are given to the view rather than left empty.
    let panel_h = panel::height(state, &theme).min(left.height);
    let [panel_area, spare] =
        Layout::vertical([Constraint::Length(panel_h), Constraint::Min(0)]).areas(left);
    let spare = (state.tab == Tab::Splash && spare.height >= tabs::MIN_SPARE_ROWS).then_some(spare);
    panel::draw(
        frame,
        if spare.is_some() { panel_area } else { left },
        state,
        &theme,
    );
    tabs::draw(frame, right, spare, state, &theme);
    status::message(frame, message, state, notice, &theme);
    status::status_line(frame, status, state, &theme);
    status::key_hints(frame, keys, state, &theme);
    if state.mode == Mode::Help {
        help(frame, area, &theme);
    }
}

fn too_small(frame: &mut Frame, area: Rect) {
    let text = Text::from(vec![
        Line::from(format!(
            "terminal too small (need {MIN_WIDTH}×{MIN_HEIGHT})"
        )),
        Line::from(format!("now {}×{}", area.width, area.height)),
        Line::from("enlarge the window, or press q to quit"),
    ]);
    let top = area.height.saturating_sub(3) / 2;
    let [_, middle] = Layout::vertical([Constraint::Length(top), Constraint::Min(0)]).areas(area);
    frame.render_widget(
        Paragraph::new(text)
            .centered()
            .wrap(Wrap { trim: true })
            .style(Style::default().add_modifier(Modifier::BOLD)),
        middle,
    );
}

fn header_line(frame: &mut Frame, area: Rect, state: &TuiState, theme: &Theme) {
    let mut spans = vec![Span::styled(" splashlab ", theme.bold()), Span::raw("│")];
    for t in Tab::ALL {
        if t == state.tab {
            spans.push(Span::styled(format!(" [{}] ", t.title()), theme.focus()));
        } else {
            spans.push(Span::raw(format!(" {} ", t.title())));
        }
    }
    spans.push(Span::styled(
        format!(
            "│ solver {} · preview {}",
            state.solver_name,
            if state.preview.solver.is_empty() {
                "none"
            } else {
                &state.preview.solver
            }
        ),
        theme.dim(),
    ));
    frame.render_widget(Paragraph::new(Line::from(spans)), area);
}

/// The `?` screen.
pub const HELP: &[(&str, &str)] = &[
    ("↑ ↓  or  k j", "move between fields"),
    (
        "← →  or  h l",
        "change the value (Shift or H L: the larger step the panel shows)",
    ),
    (
        "0–9 .",
        "type a number into a numeric field; Enter sets, Esc drops",
    ),
    (
        "=",
        "type a number (also in the Log view, where digits record)",
    ),
    (
        "Enter",
        "run the full solver for this scenario (worker thread)",
    ),
    ("Esc", "cancel the running solver / drop an edit or message"),
    ("t", "toggle the study's Table 1 (chart in percent of 80°)"),
    (
        "Tab  Shift-Tab",
        "next / previous view: Splash, Entry, Palm, Log",
    ),
    ("PgUp PgDn", "scroll the palm advice"),
    (
        "[ ]  Home End",
        "Entry view: snapshot back / forward; first / end (also { })",
    ),
    ("1 2 3 4", "Log view: record rip / small / medium / large"),
    (
        "a  d  u",
        "Log view: athlete, dive number, undo the last entry",
    ),
    ("e", "export the chart's results to CSV"),
    (
        "s",
        "save the scenario (TOML): what you set, not what follows",
    ),
    ("o", "open a scenario (TOML or JSON)"),
    ("Ctrl-U  ~", "in a prompt: clear the line; ~ is your home"),
    ("?", "this help"),
    ("q  or  Ctrl-C", "quit"),
];

fn help(frame: &mut Frame, area: Rect, theme: &Theme) {
    const KEY_W: usize = 16;
    let longest = HELP
        .iter()
        .map(|(_, what)| Span::raw(*what).width() + KEY_W + 1)
        .max()
        .unwrap_or(40) as u16;
    let w = (longest + 2).min(area.width);
    let inner = usize::from(w.saturating_sub(2));
    let mut lines: Vec<Line> = vec![];
    for (k, what) in HELP {
        let text_w = inner.saturating_sub(KEY_W + 1).max(10);
        for (i, part) in theme::wrap(what, text_w).into_iter().enumerate() {
            let key = if i == 0 { *k } else { "" };
            lines.push(Line::from(vec![
                Span::styled(format!(" {key:<KEY_W$}"), theme.bold()),
                Span::raw(part),
            ]));
        }
    }
    lines.push(Line::styled(" Esc or ? closes this help", theme.dim()));
    let h = (lines.len() as u16 + 2).min(area.height);
    let rect = Rect {
        x: area.x + (area.width - w) / 2,
        y: area.y + (area.height - h) / 2,
        width: w,
        height: h,
    };
    frame.render_widget(Clear, rect);
    frame.render_widget(
        Paragraph::new(lines).block(Block::bordered().title(" Keys ")),
        rect,
    );
}

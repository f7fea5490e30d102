//! The command-line contract of the foundation issue, end to end on the real binary.

use serde_json::Value;
use splashlab_e2e::run;

fn json(args: &[&str]) -> Value {
    let out = run(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("valid JSON on stdout")
}

#[test]
fn simulate_json_carries_the_whole_contract() {
    let d = json(&[
        "simulate",
        "--solver",
        "analytic",
        "--pattern",
        "flat",
        "--mass",
        "60",
        "--event",
        "platform-10",
        "--format",
        "json",
    ]);
    for key in [
        "solver",
        "scenario",
        "splash_height_m",
        "jet_apex_m",
        "splash_volume",
        "entry_duration_s",
        "history",
        "free_surface",
        "body_pressure",
        "recommendation",
        "diagnostics",
    ] {
        assert!(d.get(key).is_some(), "missing {key}");
    }
    let s = &d["scenario"];
    for key in [
        "deadrise_deg",
        "wall_length_m",
        "mass_kg",
        "entry_speed_m_s",
        "geometry",
        "motion",
        "gravity",
        "somersault",
        "omega_rad_s",
        "water_density_kg_m3",
    ] {
        assert!(s.get(key).is_some(), "scenario lacks {key}");
    }
    assert_eq!(s["deadrise_deg"], 4.0);
    let h = d["history"].as_array().unwrap();
    assert!(h.len() >= 20);
    for key in [
        "t_s",
        "penetration_m",
        "velocity_m_s",
        "force_n",
        "wetted_half_width_m",
    ] {
        assert!(h[1].get(key).is_some(), "history lacks {key}");
    }
    let r = &d["recommendation"];
    for key in [
        "palm_tilt_deg",
        "tilt_toward",
        "push_edge",
        "massage_ms",
        "splash_penalty_percent",
        "advice",
    ] {
        assert!(r.get(key).is_some(), "recommendation lacks {key}");
    }
}

#[test]
fn the_json_scenario_is_a_valid_scenario_file() {
    let dir = tempfile::tempdir().unwrap();
    let first = json(&[
        "simulate",
        "--solver",
        "analytic",
        "--angle",
        "27",
        "--geometry",
        "planar",
        "--format",
        "json",
    ]);
    let file = dir.path().join("s.json");
    std::fs::write(&file, first["scenario"].to_string()).unwrap();
    let again = json(&[
        "simulate",
        "--solver",
        "analytic",
        "--scenario",
        file.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(first["scenario"], again["scenario"]);
    assert_eq!(first["splash_height_m"], again["splash_height_m"]);
    // flags override the file
    let over = json(&[
        "simulate",
        "--solver",
        "analytic",
        "--scenario",
        file.to_str().unwrap(),
        "--angle",
        "40",
        "--format",
        "json",
    ]);
    assert_eq!(over["scenario"]["deadrise_deg"], 40.0);
    assert_eq!(over["scenario"]["geometry"], "planar");
}

#[test]
fn toml_scenario_files_work() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("dive.toml");
    std::fs::write(
        &file,
        "pattern = \"wedge\"\nevent = \"springboard-3\"\ngravity = \"off\"\n",
    )
    .unwrap();
    let d = json(&[
        "simulate",
        "--solver",
        "analytic",
        "--scenario",
        file.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(d["scenario"]["deadrise_deg"], 60.0);
    assert_eq!(d["scenario"]["gravity"], false);
    assert_eq!(d["scenario"]["event"], "springboard-3");
}

#[test]
fn bad_input_exits_2_naming_the_field() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.toml");
    std::fs::write(&bad, "deadrise_deg = [\n").unwrap();
    let unknown = dir.path().join("unknown.toml");
    std::fs::write(&unknown, "deadrise = 10\n").unwrap();
    let missing = dir.path().join("missing.toml");
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["--angle", "95"], "deadrise"),
        (vec!["--angle", "nan"], "deadrise"),
        (vec!["--mass", "-3"], "mass"),
        (vec!["--speed", "0"], "speed"),
        (vec!["--pattern", "banana"], "pattern"),
        (vec!["--event", "moon"], "event"),
        (vec!["--geometry", "sphere"], "geometry"),
        (vec!["--gravity", "maybe"], "gravity"),
        (vec!["--somersault", "sideways"], "somersault"),
        (vec!["--omega", "3"], "omega"),
        (
            vec!["--scenario", missing.to_str().unwrap()],
            "missing.toml",
        ),
        (vec!["--scenario", bad.to_str().unwrap()], "parse"),
        (vec!["--scenario", unknown.to_str().unwrap()], "deadrise"),
        (vec!["--solver", "nope"], "solver"),
        (vec!["--angle", "ten"], "angle"),
    ];
    for (args, word) in cases {
        let mut full = vec!["simulate", "--solver", "analytic"];
        if args[0] == "--solver" {
            full.truncate(1);
        }
        full.extend(args.iter());
        let out = run(&full);
        let err = String::from_utf8_lossy(&out.stderr).to_lowercase();
        assert_eq!(out.status.code(), Some(2), "{full:?}: {err}");
        assert!(
            err.contains(word),
            "{full:?}: stderr does not name {word}: {err}"
        );
        assert!(!err.contains("panick"), "{full:?}: {err}");
    }
    let out = run(&["sweep", "--solver", "analytic", "--angles", "4,90"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("angles"));
}

#[test]
fn sweep_csv_has_seven_rows_relative_to_80_degrees() {
    let out = run(&["sweep", "--solver", "analytic", "--format", "csv"]);
    assert!(out.status.success());
    let mut r = csv::Reader::from_reader(&out.stdout[..]);
    let headers = r.headers().unwrap().clone();
    assert_eq!(&headers[0], "deadrise_deg");
    assert!(headers.iter().any(|h| h == "splash_percent"));
    let rows: Vec<_> = r.records().map(|r| r.unwrap()).collect();
    assert_eq!(rows.len(), 7);
    let pct = headers.iter().position(|h| h == "splash_percent").unwrap();
    let last = rows
        .iter()
        .find(|r| r[0].parse::<f64>().unwrap() == 80.0)
        .unwrap();
    assert!((last[pct].parse::<f64>().unwrap() - 100.0).abs() < 1e-9);
    // Without 80° the largest angle is the reference, named in each row.
    let out = run(&[
        "sweep", "--solver", "analytic", "--angles", "10,30", "--format", "json",
    ]);
    let d: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(d["reference_deg"], 30.0);
}

#[test]
fn reproduce_shows_table1_and_the_mass_comparison() {
    let out = run(&["reproduce", "--format", "text"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let t = String::from_utf8_lossy(&out.stdout);
    for v in [
        "5.0",
        "12.5",
        "25.0",
        "31.3",
        "50.0",
        "62.5",
        "100.0",
        "30 kg",
        "60 kg",
        "analytic",
        // fem's mass finding names the sheet the hands throw off their edge.
        "throw off their edge",
    ] {
        assert!(t.contains(v), "missing {v} in\n{t}");
    }
    let out = run(&["reproduce", "--solver", "analytic", "--format", "csv"]);
    let mut r = csv::Reader::from_reader(&out.stdout[..]);
    assert!(r
        .headers()
        .unwrap()
        .iter()
        .any(|h| h == "analytic_splash_percent"));
    assert_eq!(r.records().count(), 7);
}

/// The sweep's rows carry the sheet the hands throw off their edge where the solver has a jet
/// along the wall (`fem` from 10°; the Generalized Wagner solution at 4° has none). Its speed
/// falls with β as Wagner's 2ċ = π V/tan β (planar) does: u tan β/(π V₀) stays between 0.8 and
/// 1 and falls with β, as the nonlinear flow departs from Wagner (measured 0.962, 0.951,
/// 0.931, 0.891, 0.845, 0.840 at 10°–80°; the sheet's earth-frame speed, V₀ the entry speed);
/// its ballistic apex is positive.
#[test]
fn the_sweep_rows_carry_the_edge_sheet() {
    let sweep = |format: &'static str| {
        [
            "sweep",
            "--solver",
            "fem",
            "--geometry",
            "planar",
            "--format",
            format,
        ]
    };
    let d = json(&sweep("json"));
    let rows = d["rows"].as_array().expect("rows");
    assert!(rows[0]["sheet_speed_m_s"].is_null(), "{}", rows[0]);
    let v0 = d["scenario"]["entry_speed_m_s"]
        .as_f64()
        .expect("entry speed");
    let wagner: Vec<f64> = rows[1..]
        .iter()
        .map(|r| {
            let u = r["sheet_speed_m_s"].as_f64().expect("a sheet from 10°");
            let beta = r["deadrise_deg"].as_f64().unwrap().to_radians();
            u * beta.tan() / (std::f64::consts::PI * v0)
        })
        .collect();
    assert!(
        wagner.iter().all(|&k| 0.8 < k && k < 1.0) && wagner.windows(2).all(|w| w[0] > w[1]),
        "{wagner:?}"
    );
    assert!(rows[1..]
        .iter()
        .all(|r| r["sheet_apex_m"].as_f64().is_some_and(|a| a > 0.0)));
    let out = run(&sweep("csv"));
    let mut r = csv::Reader::from_reader(&out.stdout[..]);
    assert!(r.headers().unwrap().iter().any(|h| h == "sheet_speed_m_s"));
}

#[test]
fn palm_advice_depends_on_the_direction() {
    let f = json(&[
        "palm",
        "--somersault",
        "forward",
        "--omega",
        "3",
        "--event",
        "platform-10",
        "--format",
        "json",
    ]);
    let b = json(&[
        "palm",
        "--somersault",
        "backward",
        "--omega",
        "3",
        "--event",
        "platform-10",
        "--format",
        "json",
    ]);
    let (f, b) = (&f["recommendation"], &b["recommendation"]);
    assert!(f["push_edge"].as_str().unwrap().contains("little"));
    assert!(b["push_edge"].as_str().unwrap().contains("thumb"));
    assert_ne!(f["tilt_toward"], b["tilt_toward"]);
    let tilt = f["palm_tilt_deg"].as_f64().unwrap();
    assert!((tilt - (3.3f64 / (2.0f64 * 9.81 * 10.5).sqrt()).atan().to_degrees()).abs() < 1e-9);
}

#[test]
fn solvers_lists_the_built_ins() {
    let d = json(&["solvers", "--format", "json"]);
    let list = d.as_array().unwrap();
    let analytic = list
        .iter()
        .find(|s| s["name"] == "analytic")
        .expect("analytic listed");
    assert_eq!(analytic["source"], "built-in");
    assert!(analytic["geometries"].as_array().unwrap().len() == 2);
}

#[test]
fn output_file_is_written_whole() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("out.json");
    let out = run(&[
        "simulate",
        "--solver",
        "analytic",
        "--format",
        "json",
        "--output",
        p.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    assert!(out.stdout.is_empty());
    let d: Value = serde_json::from_str(&std::fs::read_to_string(&p).unwrap()).unwrap();
    assert!(d["splash_height_m"].as_f64().unwrap() > 0.0);
    assert_eq!(
        std::fs::read_dir(dir.path()).unwrap().count(),
        1,
        "no temporary file left"
    );
    let out = run(&[
        "simulate",
        "--solver",
        "analytic",
        "--output",
        "/nonexistent-dir/x.txt",
    ]);
    assert_eq!(out.status.code(), Some(1));
}

#[test]
fn every_subcommand_has_help_with_examples() {
    for sub in ["simulate", "sweep", "reproduce", "palm", "solvers"] {
        let out = run(&[sub, "--help"]);
        assert!(out.status.success());
        assert!(
            String::from_utf8_lossy(&out.stdout).contains("Examples"),
            "{sub}"
        );
    }
}

fn text(args: &[&str]) -> String {
    let out = run(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn flat_and_pointed_hands_make_different_noses_from_the_same_hands() {
    let nose = |extra: &[&str]| {
        let mut args = vec!["simulate", "--solver", "analytic", "--format", "json"];
        args.extend(extra);
        let d = json(&args);
        let s = &d["scenario"];
        (
            s["deadrise_deg"].as_f64().unwrap(),
            s["wall_length_m"].as_f64().unwrap(),
            s["hand_length_m"].as_f64().unwrap(),
            s["hand_breadth_m"].as_f64().unwrap(),
        )
    };
    let (flat_beta, flat_l, hl, hb) = nose(&["--pattern", "flat"]);
    let (pointed_beta, pointed_l, _, _) = nose(&["--pattern", "pointed"]);
    assert_eq!((flat_beta, pointed_beta), (4.0, 80.0));
    // Flat: half the breadth of the grab; pointed: the hand's length.
    assert_eq!(flat_l, hb / 2.0);
    assert_eq!(pointed_l, hl);
    // The hands given set the nose; an explicit wall length still means exactly that.
    let (_, l, hl, _) = nose(&["--pattern", "pointed", "--hand-length", "0.2"]);
    assert_eq!((l, hl), (0.2, 0.2));
    let (_, l, _, _) = nose(&["--pattern", "flat", "--hand-breadth", "0.09"]);
    assert_eq!(l, 0.045);
    let (beta, l, _, _) = nose(&[
        "--pattern",
        "pointed",
        "--wall-length",
        "0.1",
        "--angle",
        "30",
    ]);
    assert_eq!((beta, l), (30.0, 0.1));
    // The text names the nose.
    let t = text(&["simulate", "--solver", "analytic", "--pattern", "pointed"]);
    assert!(t.contains("L = 180.0 mm"), "{t}");
    // Out-of-range hands exit 2 naming the field, the value and the range.
    for (flag, value, field) in [
        ("--hand-length", "0.5", "hand_length_m"),
        ("--hand-breadth", "0.01", "hand_breadth_m"),
    ] {
        let out = run(&["simulate", "--solver", "analytic", flag, value]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{err}");
        assert!(err.contains(field) && err.contains(value), "{err}");
        assert!(err.contains("allowed range"), "{err}");
    }
    // Scenario files take the hands too.
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("hands.toml");
    std::fs::write(&file, "pattern = \"pointed\"\nhand_length_m = 0.17\n").unwrap();
    let d = json(&[
        "simulate",
        "--solver",
        "analytic",
        "--scenario",
        file.to_str().unwrap(),
        "--format",
        "json",
    ]);
    assert_eq!(d["scenario"]["wall_length_m"], 0.17);
}

#[test]
fn every_sweep_convention_is_named_and_holds_what_it_says() {
    for hold in ["half-width", "wall-length", "depth"] {
        let d = json(&[
            "sweep", "--solver", "analytic", "--hold", hold, "--format", "json",
        ]);
        assert_eq!(d["hold"], hold);
        let held = d["held"]["value_m"].as_f64().unwrap();
        let rows = d["rows"].as_array().unwrap();
        assert_eq!(rows.len(), 7);
        for r in rows {
            assert_eq!(r["hold"], hold);
            let beta = r["deadrise_deg"].as_f64().unwrap().to_radians();
            let value = match hold {
                "half-width" => r["final_half_width_m"].as_f64().unwrap(),
                "wall-length" => r["wall_length_m"].as_f64().unwrap(),
                _ => r["final_penetration_m"].as_f64().unwrap(),
            };
            assert!(
                (value / held - 1.0).abs() < 1e-3,
                "{hold} at {beta}: {value} vs {held}"
            );
        }
        // CSV: the existing columns first, then the convention.
        let out = run(&[
            "sweep", "--solver", "analytic", "--hold", hold, "--format", "csv",
        ]);
        let mut r = csv::Reader::from_reader(&out.stdout[..]);
        let headers = r.headers().unwrap().clone();
        let contract = "deadrise_deg,splash_height_m,splash_percent,jet_apex_m,splash_volume,\
                        entry_duration_s,peak_force_n,final_velocity_m_s,reference_deg";
        let first: Vec<&str> = headers.iter().take(9).collect();
        assert_eq!(first.join(","), contract);
        let col = headers
            .iter()
            .position(|h| h == "hold")
            .expect("hold column");
        assert!(r.records().all(|row| &row.unwrap()[col] == hold));
        // Text: the header says what is held.
        let t = text(&["sweep", "--solver", "analytic", "--hold", hold]);
        assert!(t.contains(&format!("{hold} held")), "{t}");
    }
    // Half-width held gives a splash monotone in β, wall length held does not (for the FEM's k,
    // see the README); both are the solver's answer, not the study's.
    let d = json(&["sweep", "--solver", "analytic", "--format", "json"]);
    assert_eq!(d["hold"], "half-width", "the default convention");
    let out = run(&["sweep", "--solver", "analytic", "--hold", "mass"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("hold"));
}

#[test]
fn reproduce_names_its_convention_and_shows_the_others() {
    let t = text(&["reproduce", "--solver", "analytic", "--hold", "wall-length"]);
    assert!(t.contains("--hold wall-length"), "{t}");
    assert!(t.contains("wall-length held"), "{t}");
    assert!(t.contains("analytic half-width"), "{t}");
    assert!(t.contains("analytic depth"), "{t}");
    assert!(t.contains("80/4"), "{t}");
    assert!(t.contains("mm)"), "mm beside the percentages: {t}");
    assert!(t.contains("fixed time"), "the mass question: {t}");
    let out = run(&[
        "reproduce",
        "--solver",
        "analytic",
        "--hold",
        "depth",
        "--format",
        "csv",
    ]);
    let mut r = csv::Reader::from_reader(&out.stdout[..]);
    let headers = r.headers().unwrap().clone();
    assert_eq!(
        &headers[2], "analytic_splash_percent",
        "existing columns first"
    );
    let col = headers
        .iter()
        .position(|h| h == "hold")
        .expect("hold column");
    assert!(r.records().all(|row| &row.unwrap()[col] == "depth"));
    let d = json(&["reproduce", "--solver", "analytic", "--format", "json"]);
    assert_eq!(d["hold"], "half-width");
    assert_eq!(d["solvers"][0]["held"]["hold"], "half-width");
    assert_eq!(d["solvers"][0]["patterns"].as_array().unwrap().len(), 5);
}

#[test]
fn flat_hands_from_the_10_m_platform_get_the_compressibility_warning() {
    let d = json(&[
        "simulate",
        "--solver",
        "analytic",
        "--pattern",
        "flat",
        "--event",
        "platform-10",
        "--format",
        "json",
    ]);
    let warnings = d["diagnostics"]["warnings"].as_array().unwrap();
    assert!(
        warnings
            .iter()
            .any(|w| w.as_str().unwrap().contains("compressibility")),
        "{warnings:?}"
    );
    let t = text(&["simulate", "--solver", "analytic", "--pattern", "flat"]);
    assert!(t.contains("warning: compressibility"), "{t}");
    assert!(t.contains("upper bound"), "{t}");
    let d = json(&[
        "simulate",
        "--solver",
        "analytic",
        "--pattern",
        "pointed",
        "--format",
        "json",
    ]);
    let warnings = d["diagnostics"]["warnings"].as_array().unwrap();
    assert!(
        !warnings
            .iter()
            .any(|w| w.as_str().unwrap().contains("compressibility")),
        "{warnings:?}"
    );
}

#[test]
fn the_splash_chart_names_the_patterns_and_the_jet_apex_is_an_upper_bound() {
    let dir = tempfile::tempdir().unwrap();
    let sweep = dir.path().join("sweep.svg");
    let sim = dir.path().join("sim.svg");
    text(&[
        "sweep",
        "--solver",
        "analytic",
        "--plot",
        sweep.to_str().unwrap(),
    ]);
    text(&[
        "simulate",
        "--solver",
        "analytic",
        "--plot",
        sim.to_str().unwrap(),
    ]);
    let (sweep, sim) = (
        std::fs::read_to_string(sweep).unwrap(),
        std::fs::read_to_string(sim).unwrap(),
    );
    // Without a font the charts carry no text at all; with one, the words are there.
    if sweep.contains("<text") {
        for p in [
            "flat",
            "fist",
            "cupped",
            "wedge",
            "pointed",
            "half-width held",
        ] {
            assert!(sweep.contains(p), "sweep chart lacks {p}");
        }
        assert!(sim.contains("upper bound"), "simulate chart");
    }
}

#[test]
fn palm_optimize_gives_the_optimal_tilt_and_its_curve() {
    let forward =
        "palm --somersault forward --omega 3 --event platform-10 --optimize --format json";
    let d = json(&forward.split(' ').collect::<Vec<_>>());
    let best = d["optimal_tilt_deg"].as_f64().unwrap();
    let curve = d["curve"].as_array().unwrap();
    assert!(curve.len() >= 41);
    let at = |p: &Value| {
        (
            p["tilt_deg"].as_f64().unwrap(),
            p["splash_height_m"].as_f64().unwrap(),
        )
    };
    // The curve is solved (it varies), and its points and the optimum are the oblique entries
    // `simulate` gives for the same plan, solved through the other command: the hands'
    // section (planar) at that tilt, moving sideways at the optimum's ωR.
    let min = curve
        .iter()
        .map(at)
        .fold((0.0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a });
    let max = curve.iter().map(|p| at(p).1).fold(0.0, f64::max);
    assert!(max > 2.0 * min.1);
    let u = d["optimum"]["horizontal_speed_m_s"].as_f64().unwrap();
    let simulated = |tilt: f64| {
        let (tilt, u) = (format!("{tilt}"), format!("{u}"));
        let args = "simulate --somersault forward --omega 3 --event platform-10 --solver \
                    analytic --geometry planar --format json --palm-tilt";
        let mut a: Vec<&str> = args.split_whitespace().collect();
        a.extend([tilt.as_str(), "--horizontal-speed", u.as_str()]);
        json(&a)["splash_height_m"].as_f64().unwrap()
    };
    let optimum_splash = d["optimum"]["splash_height_m"].as_f64().unwrap();
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    assert!(rel(simulated(best), optimum_splash) < 1e-9, "{best}");
    for p in [&curve[0], &curve[curve.len() / 3], &curve[curve.len() - 1]] {
        let (tilt, splash) = at(p);
        assert!(rel(simulated(tilt), splash) < 1e-9, "tilt {tilt}");
    }
    // The study's rule beside it, and the model named.
    let o = &d["optimum"];
    assert!((o["kinematic_tilt_deg"].as_f64().unwrap() - 12.9).abs() < 0.1);
    assert_eq!(o["solver"], "analytic");
    let rec = &d["recommendation"];
    assert!(rec["penalty_model"]
        .as_str()
        .unwrap()
        .starts_with("oblique entry"));
}

#[test]
fn a_tilted_palm_runs_on_the_analytic_solver_and_is_refused_by_a_symmetric_one() {
    let d = json(&[
        "simulate",
        "--solver",
        "analytic",
        "--geometry",
        "planar",
        "--pattern",
        "flat",
        "--palm-tilt",
        "13",
        "--horizontal-speed",
        "3.3",
        "--format",
        "json",
    ]);
    let v = &d["diagnostics"]["values"];
    assert_eq!(v["deadrise_right_deg"].as_f64().unwrap(), 17.0);
    assert!(v["splash_height_right_m"].as_f64().unwrap() > 0.0);
    // Both sides in the surface: negative r on the −r side.
    let s = d["free_surface"].as_array().unwrap();
    assert!(s.iter().any(|p| p["r_m"].as_f64().unwrap() < 0.0));
    assert!(s.iter().any(|p| p["r_m"].as_f64().unwrap() > 0.0));
    let out = run(&["simulate", "--geometry", "planar", "--palm-tilt", "13"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("nose_tilt_deg = 13"), "{err}");
}

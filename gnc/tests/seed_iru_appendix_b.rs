//! Seed 9.6.2.1 Appendix B: IRU alignment test results, through `gnc::study::iru_appendix_b`
//! (the setup of Tables B-1 to B-4; see that module for the heading bias and why).
//!
//! * `val_appendix_b_centred_limit_cycle_misses_three_figures`: the literal reading (limit
//!   cycle centred on Table B-4's attitude) reproduces B-3 and B-4 and not the other three.
//! * `val_appendix_b_heading_bias_reproduces_the_five_figures`: the bias estimated from the
//!   seed's figures and narrative reproduces all five within one run's error, and the FOV
//!   radius fitted beside it is the seed's 8.5 deg.
//! * `val_appendix_b_delays`, `val_appendix_b_fig_b7_area_scaling`: the delay statements
//!   and Fig. B-7.
//! * `seed_iru_two_star_alignment_residual`: the residual error of a two-star alignment.
//!
//! `cargo run --release -- study iru-alignment` prints the full report.

use gnc::io::StarSighting;
use gnc::nav::iru::{
    AlignmentConfig, FinalCheck, SightingPlan, StarTable, measured_star_eci, plan_sightings,
    two_star_alignment,
};
use gnc::rng::SplitMix64;
use gnc::study::iru_appendix_b::{
    CHI2_95_4DOF, CHI2_95_5DOF, ESTIMATED_HEADING_BIAS_DEG, NOMINAL_ATTITUDE_DEG, ORBITS,
    OrbitGeometry, Setup, StudyConfig, StudyReport, run_study, seed_orbit_stats, seed_z_scores,
};
use nalgebra::UnitQuaternion;
use std::sync::OnceLock;

const CATALOG: &str = include_str!("../../data/stars/seed_appendix_a.csv");

fn table() -> StarTable {
    let t = StarTable::from_csv_str(CATALOG).unwrap();
    assert_eq!(t.stars.len(), 153);
    t
}

/// The study with its defaults (100 draws, seed 2029), computed once for every test here.
fn report() -> &'static StudyReport {
    static REPORT: OnceLock<StudyReport> = OnceLock::new();
    REPORT.get_or_init(|| {
        let r = run_study(&table(), &StudyConfig::default());
        println!("{r}");
        r
    })
}

#[test]
fn val_appendix_b_centred_limit_cycle_misses_three_figures() {
    let r = report();
    let z = seed_z_scores(&r.centred);
    let (chi2, _) = r.chi2();
    println!("centred: z {z:.1?}, chi-square {chi2:.1} (5 dof, 95 % bound {CHI2_95_5DOF})");
    // B-3 and B-4 agree; B-1, B-2 and B-5 do not: the reason the heading bias is needed
    for (k, agrees) in [false, false, true, true, false].into_iter().enumerate() {
        assert_eq!(
            z[k].abs() <= 2.0,
            agrees,
            "{}: z {:.1}",
            ORBITS[k].figure,
            z[k]
        );
    }
    assert!(chi2 > 3.0 * CHI2_95_5DOF, "{chi2}");
}

#[test]
fn val_appendix_b_heading_bias_reproduces_the_five_figures() {
    let r = report();
    let fit = r
        .fit
        .as_ref()
        .expect("the default study estimates the bias");
    println!("heading bias: {fit}");
    assert!((6.0..=12.0).contains(&fit.figures_bias_deg), "{fit:?}");
    assert!(
        fit.interval_deg.0 < fit.bias_deg && fit.bias_deg < fit.interval_deg.1,
        "{fit:?}"
    );
    // the documented estimate is what the default study finds
    assert!(
        (fit.bias_deg - ESTIMATED_HEADING_BIAS_DEG).abs() < 0.05,
        "estimate {:.2} deg, ESTIMATED_HEADING_BIAS_DEG {ESTIMATED_HEADING_BIAS_DEG}",
        fit.bias_deg
    );
    // chi-square falls by more than an order of magnitude from the centred reading
    let best = fit.curve.iter().map(|p| p.chi2).fold(f64::MAX, f64::min);
    assert!(fit.curve[0].chi2 > 10.0 * best);

    let z = seed_z_scores(&r.biased);
    let (_, chi2) = r.chi2();
    println!(
        "at {:.1} deg: z {z:.1?}, chi-square {chi2:.1} (4 dof, 95 % bound {CHI2_95_4DOF})",
        r.bias_deg
    );
    assert!(z.iter().all(|z| z.abs() <= 2.0), "{z:?}");
    assert!(chi2 < CHI2_95_4DOF, "{chi2}");
    // the FOV radius is not fitted, yet the figures pick the seed's 8.5 deg at this bias
    assert_eq!(r.recovered_fov_deg(), 8.5, "{:?}", r.fov_curve);

    // the narrative's 25-35 min gap (the forward sensor finds nothing) never happens
    // centred and is common at the bias
    let [n0, n1] = &r.narrative;
    assert_eq!(n0.sparse_gap, 0, "{n0:?}");
    assert!(n1.sparse_gap * 10 >= n1.runs, "{n1:?}");
    assert!(n1.all_three >= n0.all_three, "{n0:?} {n1:?}");
}

/// Seed App. B: "there were no instances in which the delay exceeded the ten minutes
/// allowed"; the worst-case share of trials needing a thruster inhibit about 67 %.
#[test]
fn val_appendix_b_delays() {
    let r = report();
    for (label, stats) in [("centred", &r.centred), ("bias", &r.biased)] {
        let points: usize = stats.iter().map(|s| 180 * s.runs).sum();
        let none: usize = stats.iter().map(|s| s.not_possible).sum();
        let worst_inhibit = stats[..5]
            .iter()
            .map(|s| 100.0 - s.mean_pct)
            .fold(0.0f64, f64::max);
        println!(
            "{label}: {none} of {points} points find no pair within 10 min; worst orbit needs an inhibit in {worst_inhibit:.1} % of trials (seed: about 67 %)"
        );
        assert!(stats.iter().all(|s| s.max_delay_s <= 600.0));
        assert!((none as f64) < 1e-3 * points as f64, "{none}");
    }
    let worst = r.biased[..5]
        .iter()
        .map(|s| 100.0 - s.mean_pct)
        .fold(0.0f64, f64::max);
    assert!((worst - 66.8).abs() < 6.0, "{worst}");
}

/// Fig. B-7: with the FOV radius reduced from 8.5 to 5.0 deg the immediate percentage of
/// the orbit perpendicular to the ecliptic scales roughly with the FOV area at the bias (not
/// centred), and the average delay grows strongly.
#[test]
fn val_appendix_b_fig_b7_area_scaling() {
    let r = report();
    let [centred, biased] = &r.fov_scaling;
    let area = biased.area_ratio(8.5);
    for (label, s) in [("centred", centred), ("bias", biased)] {
        println!(
            "Fig. B-7 {label}: immediate {:.1} % -> {:.1} % (ratio {:.2}, area ratio {area:.2}); mean delay ratio {:.2} (inverse area {:.2})",
            s.full.mean_pct,
            s.reduced.mean_pct,
            s.pct_ratio(),
            s.delay_ratio(),
            1.0 / area
        );
    }
    assert!(
        (biased.pct_ratio() - area).abs() < 0.1,
        "{}",
        biased.pct_ratio()
    );
    assert!(
        (centred.pct_ratio() - area).abs() > 0.1,
        "{}",
        centred.pct_ratio()
    );
    assert!(biased.delay_ratio() > 2.0, "{}", biased.delay_ratio());
}

/// Residual error of a two-star alignment: the full sequence (star selection, auto-optics
/// command, 2-deg reacquisition raster, marks with tracker noise, star-angle check, TRIAD
/// torquing angles, final check) from a 1 deg (3-sigma) initial misalignment, on the
/// equatorial App. B orbit.
#[test]
fn seed_iru_two_star_alignment_residual() {
    let table = table();
    let setup = Setup::default();
    let mounts = setup.mounts();
    let sel = setup.selection;
    let acfg = AlignmentConfig::default();
    let geo = OrbitGeometry::new(&ORBITS[3]);
    for (label, sigma_track) in [
        ("1 arcmin (requirement)", 1.0f64 / 60.0),
        ("30 arcsec (track mode)", 0.5 / 60.0),
    ] {
        let sigma = sigma_track.to_radians();
        let mut g = SplitMix64::new(7);
        let (mut n, mut sum2, mut sum2_axis, mut star_fail, mut reacq_fail) =
            (0usize, 0.0, nalgebra::Vector3::zeros(), 0usize, 0usize);
        let mut checks = [0usize; 3];
        for k in 0..2000 {
            let t0 = 30.0 * (k % 180) as f64;
            let ph = [g.uniform(), g.uniform(), g.uniform()];
            let ang: [f64; 3] = std::array::from_fn(|a| {
                NOMINAL_ATTITUDE_DEG[a] + setup.limit_cycle(a, t0, ph[a]).0
            });
            let q_true = geo.attitude(t0, ang);
            let q_hat = UnitQuaternion::from_scaled_axis(g.normal3() * (1.0f64 / 3.0).to_radians())
                * q_true;
            // plan with the navigated attitude (what the FCC knows)
            let plan = plan_sightings(&table, &mounts, t0, |_| q_hat, |t| geo.sky(t), &sel);
            let SightingPlan::Immediate { first, second } = plan else {
                continue;
            };
            let mut meas = Vec::new();
            for st in [first, second] {
                let u = table.get(st.star_id).unwrap().u_eci;
                let m = &mounts[st.tracker];
                let (a_cmd, b_cmd) = gnc::nav::iru::auto_optics_command(&u, m, &q_hat);
                // truth line of sight with tracker noise
                let s_true = m.q_eci_to_sensor(&q_true) * u;
                let mut sg = StarSighting {
                    t_s: t0,
                    tracker: st.tracker,
                    los_sensor: s_true,
                    star_id: Some(st.star_id),
                    status: gnc::io::SensorStatus::Valid,
                };
                let (a, b) = sg.alpha_beta();
                if (a - a_cmd).abs() > 1f64.to_radians() || (b - b_cmd).abs() > 1f64.to_radians() {
                    reacq_fail += 1; // outside the 2 x 2 deg raster: full-field search
                }
                sg = StarSighting::from_alpha_beta(
                    t0,
                    st.tracker,
                    a + sigma * g.normal(),
                    b + sigma * g.normal(),
                    Some(st.star_id),
                );
                meas.push((u, measured_star_eci(&sg, m, &q_hat)));
            }
            let r = two_star_alignment(
                &meas[0].0,
                &meas[1].0,
                &meas[0].1,
                &meas[1].1,
                &q_hat,
                t0,
                t0 - 3600.0,
                &acfg,
            )
            .unwrap();
            if !r.star_check_passed {
                star_fail += 1;
            }
            checks[match r.final_check {
                FinalCheck::Accept => 0,
                FinalCheck::Marginal => 1,
                FinalCheck::Reject => 2,
            }] += 1;
            // residual rotation true body -> corrected body, body axes
            let e = (r.q_eci_to_body_corrected * q_true.inverse()).scaled_axis();
            sum2 += e.norm_squared();
            sum2_axis += e.component_mul(&e);
            n += 1;
        }
        let rms = (sum2 / n as f64).sqrt().to_degrees() * 3600.0;
        let axis = (sum2_axis / n as f64).map(|v| v.sqrt().to_degrees() * 3600.0);
        println!(
            "two-star alignment, tracker {label}: {n} alignments, residual error RMS {rms:.1} arcsec (axes {:.1}, {:.1}, {:.1}); star-angle check failed {star_fail}, outside the reacquisition raster {reacq_fail}; final check accept/marginal/reject {:?} (initial error 0.33 deg 1-sigma per axis)",
            axis.x, axis.y, axis.z, checks
        );
        assert!(n > 500);
        assert!(rms < 4.0 * sigma_track * 3600.0);
    }
}

/// The search behind the module docs' claim that the heading bias is the only family of
/// sensor-triad orientations that fits the five figures: random orientations of the body
/// (Haar-uniform Euler angles), no limit cycle, one run per orbit; prints the best fits
/// with the angles of their sensors from the orbit normal (the centred layout: 90, 30,
/// 150 deg; the biased: about 82, 38, 158 deg).
#[test]
#[ignore = "diagnostic: cargo test --release -p gnc --test seed_iru_appendix_b -- --ignored --nocapture"]
fn diag_appendix_b_random_triad_orientations() {
    let table = table();
    let mut g = SplitMix64::new(20_000);
    let mut fits = Vec::new();
    for _ in 0..3000 {
        let roll = g.uniform_in(-180.0, 180.0);
        let pitch = g.uniform_in(-1.0, 1.0).asin().to_degrees();
        let yaw = g.uniform_in(-180.0, 180.0);
        let setup = Setup {
            nominal_deg: [roll, pitch, yaw],
            deadband_deg: 0.0,
            ..Default::default()
        };
        let st = seed_orbit_stats(&table, &setup, &[[0.0; 3]]);
        // one run each: compare with the seed's scatter of about 3 points per figure
        let chi2: f64 = st
            .iter()
            .zip(&ORBITS)
            .map(|(s, o)| ((s.mean_pct - o.seed_pct.unwrap()) / 3.0).powi(2))
            .sum();
        fits.push((chi2, setup.nominal_deg));
    }
    fits.sort_by(|a, b| a.0.total_cmp(&b.0));
    let geo = OrbitGeometry::new(&ORBITS[3]);
    for (chi2, ang) in fits.iter().take(12) {
        let q = geo.attitude(0.0, *ang);
        let h = geo.i2o(0.0).transpose().column(2).into_owned();
        let colat: Vec<f64> = Setup::default()
            .mounts()
            .iter()
            .map(|m| {
                let s = gnc::nav::iru::selection::boresight_eci(m, &q);
                s.dot(&h).clamp(-1.0, 1.0).acos().to_degrees()
            })
            .collect();
        println!(
            "chi2 {chi2:5.1}  (roll, pitch, yaw) = ({:7.1}, {:6.1}, {:7.1})  sensors from the orbit normal {:.0} / {:.0} / {:.0} deg",
            ang[0], ang[1], ang[2], colat[0], colat[1], colat[2]
        );
    }
}

//! The paper's three cases as data (Young, Schy & Johnson 1978): the 1-g trim (Figs. 3
//! and 6), the -0.65-g manoeuvre (Figs. 4, 7 and 8) and the 2.1-g pull-up (Figs. 5 and 9),
//! each with what the paper says, how it is checked and within what tolerance.

use super::{Case, CaseScenario, CaseSweep, Check, CountSpan, Statement, ThresholdScan, Until};
use crate::model::Gravity;

const SWEEP: CaseSweep = CaseSweep {
    da_from_deg: 0.0,
    da_to_deg: 30.0,
    da_step_deg: 0.5,
    alpha_range_deg: (-30.0, 60.0),
    qr_term: false,
    theta0_deg: 0.0,
};

/// Fold tolerance of tests/paper.rs and the data README's targets.
const FOLD_TOL_DEG: f64 = 1.5;
/// Normalised distances of `sim::verify` (near a PSS; a jump).
const NEAR: f64 = 0.3;
const JUMP_DISTANCE: f64 = 0.75;
/// tests/sim.rs: a post-jump window mean within 0.4 of the high-roll-rate PSS.
const LANDS_WITHIN: f64 = 0.4;

fn grid(from: f64, to: f64, step: f64) -> Vec<f64> {
    let n = ((to - from) / step).round() as usize;
    (0..=n).map(|k| from + step * k as f64).collect()
}

fn trim_statement(figure: &'static str, paper: &'static str, alpha: f64) -> Statement {
    Statement {
        id: "trim",
        figure,
        paper,
        check: Check::Trim {
            alpha_deg: alpha,
            tol_deg: 0.05,
        },
        tolerance: "alpha within 0.05 deg; close: a stable symmetric trim at another alpha",
    }
}

/// Threshold tolerance: below the 1-deg step of the scans, so that a
/// threshold one scan step from the paper's is "close", not "agrees".
const THRESHOLD_TOL_DEG: f64 = 0.5;

fn threshold_statements(
    figure: &'static str,
    constant: (&'static str, f64),
    varying: (&'static str, f64),
) -> [Statement; 3] {
    [
        Statement {
            id: "threshold-constant",
            figure,
            paper: constant.0,
            check: Check::Threshold {
                scan: "constant-gravity",
                da_deg: constant.1,
                tol_deg: THRESHOLD_TOL_DEG,
            },
            tolerance: "threshold within 0.5 deg (scan step 1 deg, so one step late is close); close: a threshold elsewhere",
        },
        Statement {
            id: "threshold-varying",
            figure,
            paper: varying.0,
            check: Check::Threshold {
                scan: "varying-gravity",
                da_deg: varying.1,
                tol_deg: THRESHOLD_TOL_DEG,
            },
            tolerance: "threshold within 0.5 deg (scan step 1 deg, so one step late is close); close: a threshold elsewhere",
        },
        Statement {
            id: "threshold-order",
            figure,
            paper: "(the two thresholds above) varying gravity needs more aileron than constant gravity",
            check: Check::ThresholdOrder {
                lower: "constant-gravity",
                higher: "varying-gravity",
            },
            tolerance: "strictly larger; close: equal, or no varying-gravity jump on the scan",
        },
    ]
}

/// 1-g trim, de = -2.8 deg (Figs. 3 and 6): no jump.
pub fn one_g() -> Case {
    Case {
        id: "one-g",
        title: "1-g trim (de = -2.8 deg): no jump",
        figures: vec![3, 6],
        de_deg: -2.8,
        paper_trim_alpha_deg: 5.4,
        paper_load_factor_g: 1.0,
        sweep: SWEEP,
        scenarios: vec![
            CaseScenario {
                id: "fig6-da15",
                figure: 6,
                title: "roll from the 1-g trim, da = 15 deg",
                schedule: "0:da=15",
                t_end_s: 30.0,
                gravity: Gravity::Varying,
            },
            CaseScenario {
                id: "fig6-da30",
                figure: 6,
                title: "roll from the 1-g trim, da = 30 deg",
                schedule: "0:da=30",
                t_end_s: 30.0,
                gravity: Gravity::Varying,
            },
        ],
        scans: vec![ThresholdScan {
            id: "varying-gravity",
            title: "steady aileron 5..30 deg, varying gravity",
            da_deg: grid(5.0, 30.0, 5.0),
            t_end_s: 30.0,
            gravity: Gravity::Varying,
        }],
        statements: vec![
            trim_statement("Fig. 6", "initiated from 1-g trim condition (de = -2.8 deg, alpha0 = 5.4 deg)", 5.4),
            Statement {
                id: "five-pss",
                figure: "Fig. 3",
                paper: "there are five PSS solutions at each aileron input",
                check: Check::Counts {
                    spans: vec![CountSpan {
                        from_da_deg: 0.0,
                        to: Until::End,
                        count: 5,
                    }],
                },
                tolerance: "exactly 5 at every seed aileron 0..30 (step 0.5); close: at least half of them",
            },
            Statement {
                id: "only-basic-stable",
                figure: "Fig. 3",
                paper: "The basic solution (curve 1 ...) represents the only stable condition. All other PSS solutions are either divergent or oscillatory unstable.",
                check: Check::OnlyBasicStable {
                    until: Until::End,
                    tol_deg: 0.0,
                    close_deg: 7.0,
                },
                tolerance: "at every seed aileron; close: up to 7 deg before the end of the sweep",
            },
            Statement {
                id: "no-jump",
                figure: "Fig. 3",
                paper: "the basic solution remains stable for all aileron deflections",
                check: Check::BasicPersists,
                tolerance: "no fold of the basic solution, stable over 0..30 deg",
            },
            Statement {
                id: "far-apart",
                figure: "Fig. 3",
                paper: "Although the basic p solutions of Fig. 3 do seem to come close, the alpha solutions are still far apart at da = 30 deg.",
                check: Check::FarApart {
                    min_distance: 0.5,
                    close_distance: NEAR,
                },
                tolerance: "closest approach of the basic to another curve > 0.5 (normalised p, alpha/10 deg, beta/10 deg); close: > 0.3",
            },
            Statement {
                id: "fig6-da15",
                figure: "Fig. 6",
                paper: "Calculated roll-rate responses to aileron values of 15 and 30 deg ... the responses are close to the PSS prediction",
                check: Check::Follows {
                    scenario: "fig6-da15",
                    p_negative: false,
                },
                tolerance: "settled within 0.3 of the basic PSS, no jump (sim::verify); close: no jump",
            },
            Statement {
                id: "fig6-da30",
                figure: "Fig. 6",
                paper: "Calculated roll-rate responses to aileron values of 15 and 30 deg ... the responses are close to the PSS prediction",
                check: Check::Follows {
                    scenario: "fig6-da30",
                    p_negative: false,
                },
                tolerance: "settled within 0.3 of the basic PSS, no jump (sim::verify); close: no jump",
            },
            Statement {
                id: "all-ailerons",
                figure: "text, Fig. 6",
                paper: "At all aileron deflections, the steady-state value for all variables was close to those predicted by the basic solution (curve 1)",
                check: Check::AllFollow {
                    scan: "varying-gravity",
                },
                tolerance: "every run of da = 5, 10, ..., 30 deg settles on the basic; close: none jumps",
            },
        ],
    }
}

/// -0.65-g manoeuvre, de = +4 deg (Figs. 4, 7, 8): the basic solution ends near da = 20 deg
/// and the aircraft jumps to a stable high-roll-rate state at positive alpha.
pub fn negative_g() -> Case {
    let [tc, tv, to] = threshold_statements(
        "text, Fig. 7",
        (
            "The jump occurred for da = 20 deg on time histories calculated with constant gravity.",
            20.0,
        ),
        (
            "On time histories that included varying gravity components, the jump occurred for aileron deflections of about 22 deg or greater.",
            22.0,
        ),
    );
    Case {
        id: "negative-g",
        title: "-0.65-g manoeuvre (de = +4 deg): jump near da = 20 deg",
        figures: vec![4, 7, 8],
        de_deg: 4.0,
        paper_trim_alpha_deg: -5.1,
        paper_load_factor_g: -0.65,
        sweep: SWEEP,
        scenarios: negative_g_scenarios(),
        scans: negative_g_scans(),
        statements: [
            vec![trim_statement(
                "Fig. 7",
                "initiated from negative-g condition (de = 4 deg, alpha0 = -5.1 deg)",
                -5.1,
            )],
            negative_g_pss_statements(),
            negative_g_history_statements(),
            vec![tc, tv, to],
        ]
        .concat(),
    }
}

/// The time histories of the -0.65-g case: Figs. 7 and 8.
fn negative_g_scenarios() -> Vec<CaseScenario> {
    vec![
        CaseScenario {
            id: "fig7",
            figure: 7,
            title: "da = 18 deg for 5 s, then 24 deg (varying gravity)",
            schedule: "0:da=18;5:da=24",
            t_end_s: 30.0,
            gravity: Gravity::Varying,
        },
        CaseScenario {
            id: "fig8",
            figure: 8,
            title: "da = 30 deg (varying gravity)",
            schedule: "0:da=30",
            t_end_s: 30.0,
            gravity: Gravity::Varying,
        },
    ]
}

/// The jump-threshold scans of the -0.65-g case, constant and varying gravity.
fn negative_g_scans() -> Vec<ThresholdScan> {
    vec![
        ThresholdScan {
            id: "constant-gravity",
            title: "steady aileron 16..26 deg, constant gravity",
            da_deg: grid(16.0, 26.0, 1.0),
            t_end_s: 30.0,
            gravity: Gravity::Constant,
        },
        ThresholdScan {
            id: "varying-gravity",
            title: "steady aileron 16..26 deg, varying gravity",
            da_deg: grid(16.0, 26.0, 1.0),
            t_end_s: 30.0,
            gravity: Gravity::Varying,
        },
    ]
}

/// What the paper says of the -0.65-g branch diagram (Fig. 4): the counts, the
/// stability, the fold near da = 20 deg and the destination of the jump.
fn negative_g_pss_statements() -> Vec<Statement> {
    vec![
        Statement {
            id: "counts",
            figure: "Fig. 4",
            paper: "For aileron levels less than about 15 deg, five PSS solutions exist ... At about da = 16 deg, two additional divergent PSS solutions appear.",
            check: Check::Counts {
                spans: vec![
                    CountSpan {
                        from_da_deg: 0.0,
                        to: Until::Deg(15.0),
                        count: 5,
                    },
                    CountSpan {
                        from_da_deg: 16.0,
                        to: Until::Fold,
                        count: 7,
                    },
                ],
            },
            tolerance: "5 at every seed aileron below 15 deg and 7 from 16 deg to the fold; close: at least half of them",
        },
        Statement {
            id: "only-basic-stable",
            figure: "Fig. 4",
            paper: "five PSS solutions exist with only the basic solution (curve 1) being stable ... for aileron levels greater than about 20 deg, the basic solution disappears, and curve 4 becomes stable",
            check: Check::OnlyBasicStable {
                until: Until::Fold,
                tol_deg: FOLD_TOL_DEG,
                close_deg: 7.0,
            },
            tolerance: "no other stable PSS up to 1.5 deg before the fold; close: up to 7 deg before it (tests/paper.rs)",
        },
        Statement {
            id: "fold",
            figure: "Fig. 4",
            paper: "for aileron levels greater than about 20 deg, the basic solution disappears ... we would expect a jump in roll rate for da greater than about 20 deg",
            check: Check::Fold {
                da_deg: 20.0,
                tol_deg: FOLD_TOL_DEG,
            },
            tolerance: "fold within 1.5 deg of 20; close: a fold elsewhere in 0..30",
        },
        Statement {
            id: "destination",
            figure: "Fig. 4",
            paper: "we would expect p to attain the levels shown on curve 4 (the positive-alpha PSS)",
            check: Check::StableDestination,
            tolerance: "a stable destination at alpha > 0 with |p| above the basic's at the fold",
        },
        Statement {
            id: "one-stable-beyond",
            figure: "Fig. 4",
            paper: "curve 4 is the only stable PSS solution at large aileron deflections",
            check: Check::OneStableBeyondFold,
            tolerance: "exactly one stable PSS, at alpha > 0, at every seed aileron beyond the fold; close: at least half",
        },
    ]
}

/// What the paper says of the -0.65-g time histories (Figs. 7 and 8): on the basic
/// solution at 5 s, the jump after about 12 s, and where they land.
fn negative_g_history_statements() -> Vec<Statement> {
    vec![
        Statement {
            id: "fig7-at-5s",
            figure: "Fig. 7",
            paper: "The p, alpha, and beta responses at 5 s are in good agreement with the PSS predictions on the basic curve of Fig. 4 for da = 18 deg.",
            check: Check::OnBasicAt {
                scenario: "fig7",
                t_s: 5.0,
                da_deg: 18.0,
                within: NEAR,
                close_within: JUMP_DISTANCE,
            },
            tolerance: "within 0.3 (normalised p, alpha/10 deg, beta/10 deg); close: 0.75",
        },
        Statement {
            id: "fig7-jump-time",
            figure: "Fig. 7",
            paper: "Finally, after around 12 s, alpha suddenly diverges toward the positive PSS solution of curve 4",
            check: Check::JumpTime {
                scenario: "fig7",
                after_s: 5.0,
                t_s: 12.0,
                tol_s: 3.0,
            },
            tolerance: "jump (sim::verify) at 12 +- 3 s; close: any jump after the 5-s step",
        },
        Statement {
            id: "fig7-destination",
            figure: "Fig. 7",
            paper: "all of the responses show violent oscillations in the vicinity of this PSS solution",
            check: Check::LandsNearStable {
                scenario: "fig7",
                within: LANDS_WITHIN,
                close_within: JUMP_DISTANCE,
            },
            tolerance: "last-5-s mean within 0.4 of a stable PSS at alpha > 0 (tests/sim.rs); close: 0.75",
        },
        Statement {
            id: "fig8",
            figure: "Fig. 8",
            paper: "Shown in Fig. 8 are p, alpha, and beta histories for an aileron of 30 deg. As shown, the postjump responses are close to the PSS predictions of Fig. 4.",
            check: Check::LandsNearStable {
                scenario: "fig8",
                within: LANDS_WITHIN,
                close_within: JUMP_DISTANCE,
            },
            tolerance: "a jump, then the last-5-s mean within 0.4 of a stable PSS at alpha > 0; close: 0.75",
        },
    ]
}

/// 2.1-g pull-up, de = -10.8 deg (Figs. 5 and 9): roll reversal, the basic solution ends near
/// da = 4 deg with nothing stable beyond.
pub fn positive_g() -> Case {
    let [tc, tv, to] = threshold_statements(
        "text, Fig. 9",
        (
            "Time histories without varying gravity components were in good agreement with the PSS predictions of Fig. 5, with the jump occurring at an aileron of about 4 deg.",
            4.0,
        ),
        (
            "When varying gravity components were included, the jump ... occurred at an aileron of about 6 deg.",
            6.0,
        ),
    );
    let follows = |id: &'static str| Check::Follows {
        scenario: id,
        p_negative: true,
    };
    Case {
        id: "positive-g",
        title: "2.1-g pull-up (de = -10.8 deg): roll reversal, jump near da = 4 deg",
        figures: vec![5, 9],
        de_deg: -10.8,
        paper_trim_alpha_deg: 16.6,
        paper_load_factor_g: 2.1,
        sweep: SWEEP,
        scenarios: vec![
            CaseScenario {
                id: "fig9-da3",
                figure: 9,
                title: "da = 3 deg (constant gravity)",
                schedule: "0:da=3",
                t_end_s: 30.0,
                gravity: Gravity::Constant,
            },
            CaseScenario {
                id: "fig9-da6",
                figure: 9,
                title: "da = 6 deg (constant gravity)",
                schedule: "0:da=6",
                t_end_s: 30.0,
                gravity: Gravity::Constant,
            },
            CaseScenario {
                id: "fig9-da15",
                figure: 9,
                title: "da = 15 deg (constant gravity)",
                schedule: "0:da=15",
                t_end_s: 30.0,
                gravity: Gravity::Constant,
            },
        ],
        scans: vec![
            ThresholdScan {
                id: "constant-gravity",
                title: "steady aileron 1..10 deg, constant gravity",
                da_deg: grid(1.0, 10.0, 1.0),
                t_end_s: 30.0,
                gravity: Gravity::Constant,
            },
            ThresholdScan {
                id: "varying-gravity",
                title: "steady aileron 1..10 deg, varying gravity",
                da_deg: grid(1.0, 10.0, 1.0),
                t_end_s: 30.0,
                gravity: Gravity::Varying,
            },
        ],
        statements: vec![
            trim_statement("Fig. 9", "initiated from positive-g condition (de = -10.8 deg, alpha0 = 16.6 deg)", 16.6),
            Statement {
                id: "roll-reversal",
                figure: "Fig. 5",
                paper: "there is a roll reversal (positive aileron normally gives positive p) in the basic solution (curve 1)",
                check: Check::RollReversal { from_da_deg: 0.25 },
                tolerance: "p < 0 at every basic-curve point with 0.25 deg < da < fold; close: at more than half",
            },
            Statement {
                id: "fold",
                figure: "Fig. 5",
                paper: "the solution disappears for ailerons greater than about 4 deg",
                check: Check::Fold {
                    da_deg: 4.0,
                    tol_deg: FOLD_TOL_DEG,
                },
                tolerance: "fold within 1.5 deg of 4; close: a fold elsewhere in 0..30",
            },
            Statement {
                id: "nothing-stable-beyond",
                figure: "Fig. 5",
                paper: "only divergent and oscillatory unstable PSS solutions exist for da > 4 deg",
                check: Check::NoStableBeyondFold,
                tolerance: "no stable PSS at any seed aileron beyond the fold; close: at least half",
            },
            Statement {
                id: "fig9-da3",
                figure: "Fig. 9",
                paper: "The roll reversal prediction of Fig. 5 is verified in Fig. 9. For da = 3 deg, the roll-rate response is in agreement with the basic solution (curve 1)",
                check: follows("fig9-da3"),
                tolerance: "settled within 0.3 of the basic PSS, no jump, mean p < 0; close: no jump",
            },
            Statement {
                id: "fig9-da6",
                figure: "Fig. 9",
                paper: "For da = 6 and 15 deg, the jump is seen to occur. Following the jump, wild oscillations occur ... since no stable solutions are present.",
                check: Check::JumpsNoStable {
                    scenario: "fig9-da6",
                },
                tolerance: "a jump (sim::verify), no stable PSS, not settled; close: a jump",
            },
            Statement {
                id: "fig9-da15",
                figure: "Fig. 9",
                paper: "For da = 6 and 15 deg, the jump is seen to occur. Following the jump, wild oscillations occur ... since no stable solutions are present.",
                check: Check::JumpsNoStable {
                    scenario: "fig9-da15",
                },
                tolerance: "a jump (sim::verify), no stable PSS, not settled; close: a jump",
            },
            tc,
            tv,
            to,
            Statement {
                id: "slower-varying",
                figure: "text, Fig. 9",
                paper: "When varying gravity components were included, the jump was slower in developing",
                check: Check::SlowerJump {
                    faster: "constant-gravity",
                    slower: "varying-gravity",
                },
                tolerance: "later jump at every scan aileron where both jump; close: at least half",
            },
        ],
    }
}

//! Body of the `schedule` target: the control-schedule parser of
//! `jumpcalc::sim` (`Schedule::parse`, text like `0:da=18;5:da=0..30@20`) on
//! arbitrary bytes (UTF-8-lossy). A schedule that parses is evaluated at its
//! breakpoints and in between. Only a panic is a finding.

use jumpcalc::model::Controls;
use jumpcalc::sim::Schedule;

pub fn run(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    if let Ok(s) = Schedule::parse(&text) {
        let base = Controls::from_deg(-2.8, 0.0, 0.0);
        let bps = s.breakpoints();
        for w in bps.windows(2).take(64) {
            let _ = s.at(&base, w[0]);
            let _ = s.at(&base, 0.5 * (w[0] + w[1]));
        }
        if let Some(&last) = bps.last() {
            let _ = s.at(&base, last + 1.0);
        }
        let _ = s.at(&base, 0.0);
    }
}

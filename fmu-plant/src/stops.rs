//! The end stops of the single-cylinder plants (`servo002`, `cyl004`): a contact at |y| beyond
//! the half stroke when the stop stiffness is positive. One start check and one contact report
//! for both, so their messages and rules stay the same.

use fmu_core::Ctx;
use hydraulics::dead_zone;

/// End stops at ±`y_stop` (m) of stiffness `k_stop` (N/m); none when `k_stop` is 0.
#[derive(Debug, Clone, Copy)]
pub struct Stops {
    pub k_stop: f64,
    pub y_stop: f64,
}

impl Stops {
    /// Whether `y` (m) is on an end stop.
    pub fn on(self, y: f64) -> bool {
        self.k_stop > 0.0 && dead_zone(y, self.y_stop) != 0.0
    }

    /// A start position `y0` (m) beyond the stops is a parameter error.
    pub fn check_start(self, y0: f64) -> Result<(), String> {
        if self.k_stop > 0.0 && y0.abs() > self.y_stop {
            return Err(format!(
                "y_start = {y0} m lies beyond the end stops at +/-y_stop = {} m",
                self.y_stop
            ));
        }
        Ok(())
    }

    /// Logs an event when the contact changed over a step ending at `t_end` (s) at `y` (m):
    /// "`model`: `body` on the end stop ..." or "... left the end stop ...". Returns the
    /// contact now.
    pub fn report(
        self,
        ctx: &mut Ctx<'_>,
        model: &str,
        body: &str,
        was: bool,
        y: f64,
        t_end: f64,
    ) -> bool {
        let now = self.on(y);
        if now != was {
            ctx.event(if now {
                format!("{model}: {body} on the end stop at t = {t_end} s, y = {y} m")
            } else {
                format!("{model}: {body} left the end stop at t = {t_end} s")
            });
        }
        now
    }
}

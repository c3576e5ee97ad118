//! Gamepads: the first connected pad's sticks as a direction in the arm view's axes, which
//! leads a followed target as the W A S D and Q E keys do. Natively through gilrs; in the page
//! through the browser's Gamepad API (standard mapping: axes 0 and 1 the left stick, 3 the
//! right stick's vertical, y down).

/// Stick travel under this is taken for none: a resting stick reads a few percent.
pub const DEAD_ZONE: f32 = 0.15;

/// The sticks' axes as read: left x, left y (down positive), right x, right y (down positive).
pub type Axes = [f32; 4];

/// The direction the sticks ask for (right, up, away: the view's axes), at most of length 1
/// per axis; None at rest. The left stick moves in the view's plane, the right stick's vertical
/// toward and away from the viewer.
pub fn direction(axes: Axes) -> Option<[f64; 3]> {
    let live = |v: f32| {
        if v.is_finite() && v.abs() > DEAD_ZONE {
            // From the dead zone's edge, so the speed starts at 0.
            f64::from((v.abs() - DEAD_ZONE) / (1.0 - DEAD_ZONE) * v.signum()).clamp(-1.0, 1.0)
        } else {
            0.0
        }
    };
    let [x, y, _, away] = axes;
    let direction = [live(x), -live(y), -live(away)];
    direction.iter().any(|v| *v != 0.0).then_some(direction)
}

/// The pads the app reads.
pub struct Gamepads {
    #[cfg(not(target_arch = "wasm32"))]
    gilrs: Option<gilrs::Gilrs>,
}

#[cfg_attr(
    target_arch = "wasm32",
    expect(clippy::derivable_impls, reason = "natively it opens gilrs")
)]
impl Default for Gamepads {
    fn default() -> Self {
        Self {
            // Without an input subsystem (a container, a remote desktop) there are no pads.
            #[cfg(not(target_arch = "wasm32"))]
            gilrs: gilrs::Gilrs::new().ok(),
        }
    }
}

impl Gamepads {
    /// The first connected pad's sticks now, None without one.
    pub fn axes(&mut self) -> Option<Axes> {
        #[cfg(not(target_arch = "wasm32"))]
        {
            use gilrs::Axis;
            let gilrs = self.gilrs.as_mut()?;
            // Events update the pads' state; the state is what is read.
            while gilrs.next_event().is_some() {}
            let (_, pad) = gilrs.gamepads().find(|(_, pad)| pad.is_connected())?;
            let value = |axis| pad.axis_data(axis).map_or(0.0, |data| data.value());
            // gilrs gives y up; the Gamepad API (and `Axes`) y down.
            Some([
                value(Axis::LeftStickX),
                -value(Axis::LeftStickY),
                value(Axis::RightStickX),
                -value(Axis::RightStickY),
            ])
        }
        #[cfg(target_arch = "wasm32")]
        {
            page_axes()
        }
    }
}

/// The first pad the page sees, by the Gamepad API.
#[cfg(target_arch = "wasm32")]
fn page_axes() -> Option<Axes> {
    use wasm_bindgen::JsCast as _;
    let pads = web_sys::window()?.navigator().get_gamepads().ok()?;
    let pad = (pads.iter())
        .filter_map(|pad| pad.dyn_into::<web_sys::Gamepad>().ok())
        .find(web_sys::Gamepad::connected)?;
    let axes = pad.axes();
    let at = |k: u32| axes.get(k).as_f64().unwrap_or(0.0) as f32;
    Some([at(0), at(1), at(2), at(3)])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_resting_stick_asks_nothing_and_a_full_one_the_whole_speed() {
        assert_eq!(
            direction([0.05, -0.1, 0.9, 0.12]),
            None,
            "within the dead zone; x right ignored"
        );
        assert_eq!(direction([1.0, 0.0, 0.0, 0.0]), Some([1.0, 0.0, 0.0]));
        // Up is y down on the stick; the right stick pushed up sends it away.
        assert_eq!(direction([0.0, -1.0, 0.0, -1.0]), Some([0.0, 1.0, 1.0]));
        let half = direction([0.575, 0.0, 0.0, 0.0]).unwrap();
        assert!((half[0] - 0.5).abs() < 1e-6, "{half:?}");
        assert_eq!(direction([f32::NAN, 2.0, 0.0, 0.0]), Some([0.0, -1.0, 0.0]));
    }
}

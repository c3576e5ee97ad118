// Computed-torque sliding mode, as the built-in smc law:
//   tau = M (qd'' - c e') + C (qd' - c e) + G - K sat(s / width)
// with s = e' + c e. With width = 0 the switch is sgn(s), which
// chatters; the sliders set c, K and the width.
fn control(x) {
    let c = x.gains.c;
    let k = x.gains.k;
    let width = x.gains.boundary_layer;
    let inertial = mul(x.M, sub(x.ddqd, scale(c, x.de)));
    let coriolis = mul(x.C, sub(x.dqd, scale(c, x.e)));
    let tau = add(add(inertial, coriolis), x.G);
    for i in 0..tau.len() {
        tau[i] -= k * saturated(x.s[i], width);
    }
    tau
}

// sgn(s), or s / width clipped to [-1, 1] inside the boundary layer.
fn saturated(s, width) {
    if width > 0.0 {
        (s / width).max(-1.0).min(1.0)
    } else if s > 0.0 {
        1.0
    } else if s < 0.0 {
        -1.0
    } else {
        0.0
    }
}

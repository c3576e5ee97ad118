// PD plus gravity compensation: tau = G(q) - Kp e - Kd e'.
// The gains are the sliders' (x.gains.kp and x.gains.kd, one per joint).
fn control(x) {
    let tau = [];
    for j in 0..x.q.len() {
        tau.push(x.G[j] - x.gains.kp[j] * x.e[j] - x.gains.kd[j] * x.de[j]);
    }
    tau
}

// Computed torque with PID on the error, on the nominal model:
//   tau = M (qd'' - kd e' - kp e - ki z) + C q' + G
// with z the integral of e. Where the model is right the error
// obeys e''' + kd e'' + kp e' + ki e = 0: a triple pole at -wn.
// x.state carries z from one call to the next.
fn control(x) {
    let wn = 8.0;                   // rad/s
    let kp = 3.0 * wn * wn;
    let kd = 3.0 * wn;
    let ki = wn * wn * wn;
    let z = if "z" in x.state { x.state.z } else { zeros(x.q.len()) };
    z = add(z, scale(x.dt, x.e));
    let feedback = add(add(scale(kd, x.de), scale(kp, x.e)), scale(ki, z));
    let v = sub(x.ddqd, feedback);
    let tau = add(add(mul(x.M, v), mul(x.C, x.dq)), x.G);
    #{ tau: tau, state: #{ z: z }, signals: #{ z1: z[0] } }
}

// The paper's law (Eq. 2 + 12): computed torque on the nominal
// model plus the L2-gain term on s = e' + c e:
//   tau = M (qd'' - c e') + C (qd' - c e) + G
//         - (1 / (2 lambda^2) + 1/2) s + dhat
// With the observer beside it, x.dhat is its estimate and this is
// the proposed law; without, the l2 law. The sliders set c, lambda.
fn control(x) {
    let c = x.gains.c;
    let lambda = x.gains.lambda;
    let k = 1.0 / (2.0 * lambda * lambda) + 0.5;
    let inertial = mul(x.M, sub(x.ddqd, scale(c, x.de)));
    let coriolis = mul(x.C, sub(x.dqd, scale(c, x.e)));
    let u = add(add(inertial, coriolis), x.G);
    let robust = scale(-k, x.s);
    if "dhat" in x {
        robust = add(robust, x.dhat);
    }
    add(u, robust)
}

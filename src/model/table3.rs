//! Table 3 of the paper: identified Yamaha R-50 parameters (Mettler), in ft, s, rad.

macro_rules! table3 {
    ($( $name:ident : $axial:expr, $forward:expr, $doc:literal; )*) => {
        /// One column of Table 3: the identified parameters of one flight condition.
        #[derive(Debug, Clone, Copy, PartialEq)]
        #[allow(non_snake_case)]
        pub struct Parameters {
            $( #[doc = $doc] pub $name: f64, )*
        }

        /// Table 3, column "Axial Flight" (hover / vertical flight).
        pub const AXIAL: Parameters = Parameters { $( $name: $axial, )* };
        /// Table 3, column "Forward Flight".
        pub const FORWARD: Parameters = Parameters { $( $name: $forward, )* };

        /// The name of every parameter as printed in Table 3, in table order.
        pub const NAMES: &[&str] = &[ $( stringify!($name), )* ];
        /// What each parameter is (with its unit), in the order of [`NAMES`].
        pub const DESCRIPTIONS: &[&str] = &[ $( $doc, )* ];
        const _: () = assert!(NAMES.len() == COUNT, "COUNT must equal the rows of Table 3");

        impl Parameters {
            /// Every parameter as `(name as printed in Table 3, value)`, in table order.
            pub fn entries(&self) -> Vec<(&'static str, f64)> {
                vec![ $( (stringify!($name), self.$name), )* ]
            }

            /// Every parameter multiplied by its factor: `factors[k]` scales the
            /// `k`-th entry of [`NAMES`] (the uncertainty scales of `model::scales`).
            #[allow(unused_assignments)] // the last increment of `k`
            pub fn scaled(&self, factors: &[f64; COUNT]) -> Parameters {
                let mut k = 0;
                Parameters {
                    $( $name: {
                        let value = self.$name * factors[k];
                        k += 1;
                        value
                    }, )*
                }
            }
        }
    };
}

/// How many parameters Table 3 has (its rows).
pub const COUNT: usize = 46;

/// The Table 3 rows that enter no equation of the paper (eq. (11) uses neither),
/// so that scaling them would change nothing: they get no uncertainty scale.
pub const IN_NO_EQUATION: [&str; 2] = ["hcg", "tauped"];

table3! {
    tauf: 0.04631, 0.03463, "Main-rotor flapping time constant (s)";
    hcg: -0.4109, -0.3212, "Height of the rotor hub above the c.g. (ft); used in no equation of the paper";
    taus: 0.3415, 0.2591, "Stabilizer-bar time constant (s)";
    Xu: -0.05046, -0.1217, "Speed damping in x (1/s)";
    Xa: -32.2, -32.2, "Rotor force derivative in x (ft/s^2/rad)";
    Xr: 0.0, -11.0, "Trim-velocity coupling of r into u' (ft/s/rad)";
    Yv: -0.1539, -0.1551, "Speed damping in y (1/s)";
    Yb: 32.2, 32.2, "Rotor force derivative in y (ft/s^2/rad)";
    Yr: 0.0, -49.2, "Trim-velocity coupling of r into v' (ft/s/rad)";
    Lu: -0.1437, 0.0, "Roll moment from u (rad/s/ft)";
    Lv: 0.1432, 0.0, "Roll moment from v (rad/s/ft)";
    Lw: 0.0, -0.2131, "Roll moment from w (rad/s/ft)";
    Lb: 166.1, 213.2, "Flapping spring derivative, roll (1/s^2)";
    Mu: -0.05611, 0.0, "Pitch moment from u (rad/s/ft)";
    Mv: -0.0585, 0.0, "Pitch moment from v (rad/s/ft)";
    Mw: 0.0, 0.07284, "Pitch moment from w (rad/s/ft)";
    Ma: 82.57, 108.0, "Flapping spring derivative, pitch (1/s^2)";
    Ba: 0.3681, 0.4194, "Rotor cross coupling of a into b";
    Bd: 0.7103, 0.6638, "Stabilizer-bar input to lateral flapping";
    Ab: -0.1892, -0.1761, "Rotor cross coupling of b into a";
    Ac: 0.6439, 0.5773, "Stabilizer-bar input to longitudinal flapping";
    Zb: -131.2, 0.0, "Rotor force derivative in z from b (ft/s^2/rad)";
    Za: -9.748, 0.0, "Rotor force derivative in z from a (ft/s^2/rad)";
    Zw: -0.6141, -1.011, "Heave damping (1/s)";
    Zr: 0.9303, 0.0, "Heave from yaw rate (ft/s/rad)";
    Zp: 0.0, 11.0, "Trim-velocity coupling of p into w' (ft/s/rad)";
    Zq: 0.0, 49.2, "Trim-velocity coupling of q into w' (ft/s/rad)";
    Np: -3.525, 0.0, "Yaw moment from roll rate (1/s)";
    Nv: 0.03013, 0.4013, "Yaw moment from v (rad/s/ft)";
    Nw: 0.08568, 0.0, "Yaw moment from w (rad/s/ft)";
    Nr: -4.129, -3.897, "Yaw damping (1/s)";
    Nrfb: -33.07, -26.43, "Yaw moment from the gyro filter state (1/s^2)";
    Kr: 2.163, 2.181, "Gyro filter gain";
    Krfb: -8.258, -7.794, "Gyro filter pole (1/s)";
    Blat: 0.1398, 0.1237, "Lateral cyclic to lateral flapping";
    Blon: 0.0138, 0.02003, "Longitudinal cyclic to lateral flapping";
    Alat: 0.03127, 0.02654, "Lateral cyclic to longitudinal flapping";
    Alon: -0.1004, -0.08372, "Longitudinal cyclic to longitudinal flapping";
    Zcol: -45.84, -60.27, "Collective to heave (ft/s^2/rad)";
    Mcol: 0.0, 6.98, "Collective to pitch moment (1/s^2)";
    Ncol: -3.329, 0.0, "Collective to yaw moment (1/s^2)";
    Nped: 33.07, 26.43, "Pedal to yaw moment (1/s^2)";
    Dlat: 0.2731, 0.2899, "Lateral cyclic to lateral stabilizer bar";
    Clon: -0.2587, -0.225, "Longitudinal cyclic to longitudinal stabilizer bar";
    Yped: 0.0, 11.23, "Pedal to side force (ft/s^2/rad)";
    tauped: 0.0991, 0.05893, "Pedal actuator time constant (s); used in no equation of the paper";
}

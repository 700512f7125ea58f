//! The plant: Table 3 → the 13-state linear model `x' = A x + B δ` of eq. (11).
//!
//! No FFI here. See `docs/MODEL.md` (in the repository) for the model structure and
//! why two variants exist; `table3.rs` is checked against `data/table3.csv`.

pub mod layout;
pub mod paper;
pub mod scales;
pub mod table3;

use layout::{input as i, state as s, GUST_STATE, N_EXOGENOUS, N_GUSTS, N_INPUTS, N_STATES};
use nalgebra::SMatrix;

/// The 13×13 system matrix of eq. (11).
pub type SystemMatrix = SMatrix<f64, N_STATES, N_STATES>;
/// The 13×4 input matrix of eq. (11).
pub type InputMatrix = SMatrix<f64, N_STATES, N_INPUTS>;
/// The 13×3 gust matrix `E = −A[:, (u, v, w)]`.
pub type GustMatrix = SMatrix<f64, N_STATES, N_GUSTS>;
/// `[B E]` (13×7): controls and gusts, the exogenous inputs of a held interval.
pub type ExogenousMatrix = SMatrix<f64, N_STATES, N_EXOGENOUS>;

/// Gravity used throughout the paper (ft/s²).
pub const G: f64 = 32.2;

/// The two columns of Table 3.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FlightCondition {
    /// Hover and vertical (axial) flight.
    Axial,
    /// Forward flight.
    Forward,
}

/// Which reading of eq. (11) builds the matrices (`docs/MODEL.md`, "Two variants").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Variant {
    /// The matrix the paper analysed: rotor and bar rows not divided by their time
    /// constants, no trim-velocity coupling. Reproduces Table 2.
    Paper,
    /// Dimensionally consistent: rotor rows divided by τf, bar rows by τs, trim
    /// coupling `Xr, Yr, Zp, Zq` included.
    Physical,
}

impl FlightCondition {
    pub const ALL: [FlightCondition; 2] = [FlightCondition::Axial, FlightCondition::Forward];

    /// The Table 3 column of this flight condition.
    pub fn parameters(self) -> &'static table3::Parameters {
        match self {
            FlightCondition::Axial => &table3::AXIAL,
            FlightCondition::Forward => &table3::FORWARD,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            FlightCondition::Axial => "axial",
            FlightCondition::Forward => "forward",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|f| f.name() == name)
    }
}

impl Variant {
    pub const ALL: [Variant; 2] = [Variant::Paper, Variant::Physical];

    pub fn name(self) -> &'static str {
        match self {
            Variant::Paper => "paper",
            Variant::Physical => "physical",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|v| v.name() == name)
    }
}

/// The linear plant `x' = A x + B δ` for one flight condition and variant.
#[derive(Debug, Clone, PartialEq)]
pub struct Plant {
    pub flight: FlightCondition,
    pub variant: Variant,
    pub a: SystemMatrix,
    pub b: InputMatrix,
}

impl Plant {
    /// Builds `A` and `B` from Table 3 (Mettler's structure, `docs/MODEL.md`).
    pub fn new(flight: FlightCondition, variant: Variant) -> Self {
        let (a, b) = matrices(flight.parameters(), variant);
        Plant { flight, variant, a, b }
    }

    /// How a gust `g` (the air's velocity in body axes) enters: `x' = A x + B δ + E g`.
    ///
    /// The aerodynamics see the velocity relative to the air, `u − u_gust` etc.
    /// In this model every entry of A's u, v and w columns is an aerodynamic
    /// derivative (Xu, Yv, Zw, Lu, Lv, Lw, Mu, Mv, Mw, Nv, Nw; gravity and the
    /// trim coupling sit in the angle and rate columns), so `E = −A[:, (u, v, w)]`.
    pub fn gust_matrix(&self) -> GustMatrix {
        GustMatrix::from_fn(|row, k| -self.a[(row, GUST_STATE[k])])
    }

    /// `[B E]`: the input matrix of the controls and the gusts together.
    pub fn exogenous_matrix(&self) -> ExogenousMatrix {
        let mut g = ExogenousMatrix::zeros();
        g.fixed_view_mut::<N_STATES, N_INPUTS>(0, 0).copy_from(&self.b);
        g.fixed_view_mut::<N_STATES, N_GUSTS>(0, N_INPUTS).copy_from(&self.gust_matrix());
        g
    }
}

/// `A`, `B` of eq. (11) from one column of Table 3.
///
/// Rows for u, v, p, q, w, r, r_fb are eqs. (1)–(6) completed with Mettler's
/// derivatives; rows for a, b are eqs. (7)–(8), rows for c, d eqs. (9)–(10).
#[allow(non_snake_case)]
pub fn matrices(t: &table3::Parameters, variant: Variant) -> (SystemMatrix, InputMatrix) {
    let mut a = SystemMatrix::zeros();
    let mut b = InputMatrix::zeros();

    // Eq. (1): u' = Xu u - g θ + Xa a (+ Xr r)
    a[(s::U, s::U)] = t.Xu;
    a[(s::U, s::THETA)] = -G;
    a[(s::U, s::A)] = t.Xa;
    // Eq. (2): v' = Yv v + g φ + Yb b + Yped ped (+ Yr r)
    a[(s::V, s::V)] = t.Yv;
    a[(s::V, s::PHI)] = G;
    a[(s::V, s::B)] = t.Yb;
    b[(s::V, i::PED)] = t.Yped;
    // Eq. (4): p' = Lu u + Lv v + Lb b + Lw w
    a[(s::P, s::U)] = t.Lu;
    a[(s::P, s::V)] = t.Lv;
    a[(s::P, s::B)] = t.Lb;
    a[(s::P, s::W)] = t.Lw;
    // Eq. (5): q' = Mu u + Mv v + Ma a + Mw w + Mcol col
    a[(s::Q, s::U)] = t.Mu;
    a[(s::Q, s::V)] = t.Mv;
    a[(s::Q, s::A)] = t.Ma;
    a[(s::Q, s::W)] = t.Mw;
    b[(s::Q, i::COL)] = t.Mcol;
    // Kinematics (small angles): φ' = p, θ' = q
    a[(s::PHI, s::P)] = 1.0;
    a[(s::THETA, s::Q)] = 1.0;
    // Eq. (8): τf a' = -a - τf q + Ab b + Ac c + Alat lat + Alon lon
    a[(s::A, s::A)] = -1.0;
    a[(s::A, s::Q)] = -t.tauf;
    a[(s::A, s::B)] = t.Ab;
    a[(s::A, s::C)] = t.Ac;
    b[(s::A, i::LAT)] = t.Alat;
    b[(s::A, i::LON)] = t.Alon;
    // Eq. (7): τf b' = -b - τf p + Ba a + Bd d + Blat lat + Blon lon
    a[(s::B, s::B)] = -1.0;
    a[(s::B, s::P)] = -t.tauf;
    a[(s::B, s::A)] = t.Ba;
    a[(s::B, s::D)] = t.Bd;
    b[(s::B, i::LAT)] = t.Blat;
    b[(s::B, i::LON)] = t.Blon;
    // Eq. (3): w' = Za a + Zb b + Zw w + Zr r + Zcol col (+ Zp p + Zq q)
    a[(s::W, s::A)] = t.Za;
    a[(s::W, s::B)] = t.Zb;
    a[(s::W, s::W)] = t.Zw;
    a[(s::W, s::R)] = t.Zr;
    b[(s::W, i::COL)] = t.Zcol;
    // Eq. (6): r' = Np p + Nv v + Nw w + Nr r + Nrfb r_fb + Nped ped + Ncol col
    a[(s::R, s::P)] = t.Np;
    a[(s::R, s::V)] = t.Nv;
    a[(s::R, s::W)] = t.Nw;
    a[(s::R, s::R)] = t.Nr;
    a[(s::R, s::R_FB)] = t.Nrfb;
    b[(s::R, i::PED)] = t.Nped;
    b[(s::R, i::COL)] = t.Ncol;
    // Yaw-rate gyro filter: r_fb' = Kr r + Krfb r_fb
    a[(s::R_FB, s::R)] = t.Kr;
    a[(s::R_FB, s::R_FB)] = t.Krfb;
    // Eq. (10): τs c' = -c - τs q + Clon lon
    a[(s::C, s::C)] = -1.0;
    a[(s::C, s::Q)] = -t.taus;
    b[(s::C, i::LON)] = t.Clon;
    // Eq. (9): τs d' = -d - τs p + Dlat lat
    a[(s::D, s::D)] = -1.0;
    a[(s::D, s::P)] = -t.taus;
    b[(s::D, i::LAT)] = t.Dlat;

    if variant == Variant::Physical {
        for (row, tau) in [(s::A, t.tauf), (s::B, t.tauf), (s::C, t.taus), (s::D, t.taus)] {
            let scale = 1.0 / tau;
            a.row_mut(row).scale_mut(scale);
            b.row_mut(row).scale_mut(scale);
        }
        a[(s::U, s::R)] = t.Xr;
        a[(s::V, s::R)] = t.Yr;
        a[(s::W, s::P)] = t.Zp;
        a[(s::W, s::Q)] = t.Zq;
    }
    (a, b)
}

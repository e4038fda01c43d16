//! A model's variable declaration: one table per model drives get/set, start values,
//! range checks, modelDescription.xml, the documentation and the GUID.
//!
//! The value reference of a variable is its position in the table; the [`variables!`] macro
//! generates one `u32` constant per variable in the same order, so the two cannot drift.

/// FMI 2.0 base type of a scalar variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Real,
    Integer,
    Boolean,
}

/// Causality and variability are the shared vocabulary of modelDescription.xml; a declaration
/// here is a parameter, an input or an output ([`Variable::parameter`], [`Variable::input`],
/// [`Variable::output`]), fixed, tunable, discrete or continuous.
pub use fmi2_sys::schema::{Causality, Variability};

/// Which inputs an output depends on directly (feedthrough), for `ModelStructure`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dependencies {
    /// Only on the state: no direct feedthrough.
    None,
    /// On every input of the model.
    AllInputs,
    /// On the listed inputs (value references).
    Inputs(&'static [u32]),
}

/// One scalar variable. Build it with [`Variable::parameter`], [`Variable::input`],
/// [`Variable::output`] and the `const fn` modifiers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variable {
    pub name: &'static str,
    pub kind: Kind,
    pub causality: Causality,
    pub variability: Variability,
    /// Start value (parameters and inputs); Integer and Boolean are stored as f64.
    pub start: f64,
    /// SI unit as declared in UnitDefinitions ("1" for dimensionless Reals, "" otherwise).
    pub unit: &'static str,
    pub description: &'static str,
    /// Inclusive bounds checked on every set; `None` means unbounded.
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub dependencies: Dependencies,
    /// Inputs an output depends on in initialisation mode only, besides `dependencies` (an
    /// output computed from the inputs when the model is built, held over the steps after):
    /// `InitialUnknowns` lists them, `Outputs` does not.
    pub initially: &'static [u32],
}

impl Variable {
    /// A fixed Real parameter.
    pub const fn parameter(name: &'static str, start: f64, unit: &'static str, description: &'static str) -> Self {
        Variable {
            name,
            kind: Kind::Real,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            start,
            unit,
            description,
            min: None,
            max: None,
            dependencies: Dependencies::None,
            initially: &[],
        }
    }
    /// A continuous Real input.
    pub const fn input(name: &'static str, start: f64, unit: &'static str, description: &'static str) -> Self {
        Variable { causality: Causality::Input, variability: Variability::Continuous, ..Variable::parameter(name, start, unit, description) }
    }
    /// A continuous Real output without direct feedthrough.
    pub const fn output(name: &'static str, unit: &'static str, description: &'static str) -> Self {
        Variable { causality: Causality::Output, variability: Variability::Continuous, ..Variable::parameter(name, 0.0, unit, description) }
    }
    /// Turn a Real declaration into an Integer one (unit dropped).
    pub const fn integer(self) -> Self {
        Variable {
            kind: Kind::Integer,
            unit: "",
            variability: match self.variability {
                Variability::Continuous => Variability::Discrete,
                v => v,
            },
            ..self
        }
    }
    /// Turn a Real declaration into a Boolean one (unit dropped, start 0/1).
    pub const fn boolean(self) -> Self {
        Variable { kind: Kind::Boolean, ..self.integer() }
    }
    pub const fn tunable(self) -> Self {
        Variable { variability: Variability::Tunable, ..self }
    }
    pub const fn min(self, min: f64) -> Self {
        Variable { min: Some(min), ..self }
    }
    pub const fn max(self, max: f64) -> Self {
        Variable { max: Some(max), ..self }
    }
    pub const fn range(self, min: f64, max: f64) -> Self {
        self.min(min).max(max)
    }
    /// Declare the inputs this output depends on directly.
    pub const fn depends_on(self, inputs: &'static [u32]) -> Self {
        Variable { dependencies: Dependencies::Inputs(inputs), ..self }
    }
    /// Declare the inputs this output depends on in initialisation mode only (see
    /// [`Variable::initially`]).
    pub const fn initially_depends_on(self, inputs: &'static [u32]) -> Self {
        Variable { initially: inputs, ..self }
    }
    /// Declare that this output depends directly on every input.
    pub const fn feedthrough(self) -> Self {
        Variable { dependencies: Dependencies::AllInputs, ..self }
    }

    /// May `fmi2Set*` write this variable after initialization?
    pub fn settable_after_init(&self) -> bool {
        matches!(self.causality, Causality::Input) || self.variability == Variability::Tunable
    }
}

/// Declare a model's variables: one `u32` value-reference constant per variable, in table
/// order, and `pub const VARIABLES: &[Variable]`.
///
/// A family of one quantity per control channel is one line: `NAME[channels] =
/// parameter("name", [x, y, z, phi, theta, psi], "position unit", "attitude unit",
/// "description")` declares `NAME_X, NAME_Y, NAME_Z, NAME_PHI, NAME_THETA, NAME_PSI` (the
/// variables `name_x` ... `name_psi`, described "description, x" ... "description, yaw"), and
/// `output("name", "position unit", "attitude unit", "description")` the same for outputs;
/// `[xyz]` and `[angles]` declare the three position or the three attitude channels with one
/// unit. Methods after the call (`.min(0.0)`, `.feedthrough()`) apply to each member.
///
/// ```
/// mod vars {
///     use fmi2_export::Variable;
///     fmi2_export::variables! {
///         MASS = Variable::parameter("m", 0.486, "kg", "Nominal vehicle mass"),
///         GAIN[channels] = parameter("k", [1.0, 1.0, 2.0, 10.0, 10.0, 3.0], "1/s", "1/s", "Gain").min(0.0),
///         Z = Variable::output("z", "m", "Altitude (inertial, z up)"),
///     }
/// }
/// assert_eq!((vars::GAIN_X, vars::GAIN_PSI, vars::Z), (1, 6, 7));
/// assert_eq!(vars::VARIABLES[vars::GAIN_THETA as usize].name, "k_theta");
/// assert_eq!(vars::VARIABLES[vars::GAIN_PHI as usize].description, "Gain, roll");
/// assert_eq!(vars::VARIABLES[vars::Z as usize].name, "z");
/// ```
#[macro_export]
macro_rules! variables {
    // every entry read: the value references and the table
    (@munch [$($ids:ident)*] [$($decls:expr,)*]) => {
        #[allow(non_camel_case_types, clippy::upper_case_acronyms, dead_code)]
        #[repr(u32)]
        enum __ValueReference { $($ids),* }
        $( #[allow(dead_code)] pub const $ids: u32 = __ValueReference::$ids as u32; )*
        /// The variable table; a variable's value reference is its index.
        pub const VARIABLES: &[$crate::Variable] = &[ $($decls,)* ];
    };
    // six channel parameters
    (@munch [$($ids:ident)*] [$($decls:expr,)*] $base:ident[channels] = parameter($name:literal, [$x:expr, $y:expr, $z:expr, $phi:expr, $theta:expr, $psi:expr], $up:literal, $ua:literal, $d:literal) $(.$m:ident($($a:expr),*))* $(, $($rest:tt)*)?) => {
        $crate::paste::paste! { $crate::variables!(@munch [$($ids)* [<$base _X>] [<$base _Y>] [<$base _Z>] [<$base _PHI>] [<$base _THETA>] [<$base _PSI>]] [$($decls,)*
            $crate::Variable::parameter(concat!($name, "_x"), $x, $up, concat!($d, ", x")) $(.$m($($a),*))*,
            $crate::Variable::parameter(concat!($name, "_y"), $y, $up, concat!($d, ", y")) $(.$m($($a),*))*,
            $crate::Variable::parameter(concat!($name, "_z"), $z, $up, concat!($d, ", z")) $(.$m($($a),*))*,
            $crate::Variable::parameter(concat!($name, "_phi"), $phi, $ua, concat!($d, ", roll")) $(.$m($($a),*))*,
            $crate::Variable::parameter(concat!($name, "_theta"), $theta, $ua, concat!($d, ", pitch")) $(.$m($($a),*))*,
            $crate::Variable::parameter(concat!($name, "_psi"), $psi, $ua, concat!($d, ", yaw")) $(.$m($($a),*))*,
        ] $($($rest)*)?); }
    };
    // six channel outputs
    (@munch [$($ids:ident)*] [$($decls:expr,)*] $base:ident[channels] = output($name:literal, $up:literal, $ua:literal, $d:literal) $(.$m:ident($($a:expr),*))* $(, $($rest:tt)*)?) => {
        $crate::paste::paste! { $crate::variables!(@munch [$($ids)* [<$base _X>] [<$base _Y>] [<$base _Z>] [<$base _PHI>] [<$base _THETA>] [<$base _PSI>]] [$($decls,)*
            $crate::Variable::output(concat!($name, "_x"), $up, concat!($d, ", x")) $(.$m($($a),*))*,
            $crate::Variable::output(concat!($name, "_y"), $up, concat!($d, ", y")) $(.$m($($a),*))*,
            $crate::Variable::output(concat!($name, "_z"), $up, concat!($d, ", z")) $(.$m($($a),*))*,
            $crate::Variable::output(concat!($name, "_phi"), $ua, concat!($d, ", roll")) $(.$m($($a),*))*,
            $crate::Variable::output(concat!($name, "_theta"), $ua, concat!($d, ", pitch")) $(.$m($($a),*))*,
            $crate::Variable::output(concat!($name, "_psi"), $ua, concat!($d, ", yaw")) $(.$m($($a),*))*,
        ] $($($rest)*)?); }
    };
    // the three position channels
    (@munch [$($ids:ident)*] [$($decls:expr,)*] $base:ident[xyz] = parameter($name:literal, [$x:expr, $y:expr, $z:expr], $u:literal, $d:literal) $(.$m:ident($($a:expr),*))* $(, $($rest:tt)*)?) => {
        $crate::paste::paste! { $crate::variables!(@munch [$($ids)* [<$base _X>] [<$base _Y>] [<$base _Z>]] [$($decls,)*
            $crate::Variable::parameter(concat!($name, "_x"), $x, $u, concat!($d, ", x")) $(.$m($($a),*))*,
            $crate::Variable::parameter(concat!($name, "_y"), $y, $u, concat!($d, ", y")) $(.$m($($a),*))*,
            $crate::Variable::parameter(concat!($name, "_z"), $z, $u, concat!($d, ", z")) $(.$m($($a),*))*,
        ] $($($rest)*)?); }
    };
    // the three attitude channels
    (@munch [$($ids:ident)*] [$($decls:expr,)*] $base:ident[angles] = parameter($name:literal, [$phi:expr, $theta:expr, $psi:expr], $u:literal, $d:literal) $(.$m:ident($($a:expr),*))* $(, $($rest:tt)*)?) => {
        $crate::paste::paste! { $crate::variables!(@munch [$($ids)* [<$base _PHI>] [<$base _THETA>] [<$base _PSI>]] [$($decls,)*
            $crate::Variable::parameter(concat!($name, "_phi"), $phi, $u, concat!($d, ", roll")) $(.$m($($a),*))*,
            $crate::Variable::parameter(concat!($name, "_theta"), $theta, $u, concat!($d, ", pitch")) $(.$m($($a),*))*,
            $crate::Variable::parameter(concat!($name, "_psi"), $psi, $u, concat!($d, ", yaw")) $(.$m($($a),*))*,
        ] $($($rest)*)?); }
    };
    // one variable
    (@munch [$($ids:ident)*] [$($decls:expr,)*] $id:ident = $decl:expr $(, $($rest:tt)*)?) => {
        $crate::variables!(@munch [$($ids)* $id] [$($decls,)* $decl,] $($($rest)*)?);
    };
    // the entry point (last: the rules above must see the `@munch` form first)
    ($($body:tt)*) => { $crate::variables!(@munch [] [] $($body)*); };
}

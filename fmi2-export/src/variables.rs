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

/// FMI 2.0 causality (only those an FMU of this project uses).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

/// FMI 2.0 variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Set before initialization ends, constant afterwards.
    Fixed,
    /// May be changed between steps.
    Tunable,
    Discrete,
    Continuous,
}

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
/// ```
/// mod vars {
///     use fmi2_export::Variable;
///     fmi2_export::variables! {
///         MASS = Variable::parameter("m", 0.486, "kg", "Nominal vehicle mass"),
///         Z = Variable::output("z", "m", "Altitude (inertial, z up)"),
///     }
/// }
/// assert_eq!(vars::Z, 1);
/// assert_eq!(vars::VARIABLES[vars::Z as usize].name, "z");
/// ```
#[macro_export]
macro_rules! variables {
    ($( $(#[$meta:meta])* $id:ident = $decl:expr ),+ $(,)?) => {
        #[allow(non_camel_case_types, clippy::upper_case_acronyms, dead_code)]
        #[repr(u32)]
        enum __ValueReference { $($id),+ }
        $( $(#[$meta])* #[allow(dead_code)] pub const $id: u32 = __ValueReference::$id as u32; )+
        /// The variable table; a variable's value reference is its index.
        pub const VARIABLES: &[$crate::Variable] = &[ $($decl),+ ];
    };
}

//! The vocabulary of `modelDescription.xml` (FMI 2.0 §2.2.7), shared by the side that writes
//! it (`fmi2-export`) and the side that reads it (`cosim`'s import): one enum per attribute,
//! with the attribute's text both ways.

macro_rules! attribute {
    ($(#[$doc:meta])* $name:ident { $($(#[$vdoc:meta])* $variant:ident = $text:literal),+ $(,)? }) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name {
            $($(#[$vdoc])* $variant),+
        }

        impl $name {
            /// The attribute's value as the standard spells it.
            pub const fn as_str(self) -> &'static str {
                match self {
                    $($name::$variant => $text),+
                }
            }

            /// The value of an attribute's text; `None` for a text the standard does not define.
            pub fn parse(text: &str) -> Option<$name> {
                match text {
                    $($text => Some($name::$variant),)+
                    _ => None,
                }
            }
        }
    };
}

attribute! {
    /// `causality` of a ScalarVariable.
    Causality {
        Parameter = "parameter",
        CalculatedParameter = "calculatedParameter",
        Input = "input",
        Output = "output",
        Local = "local",
        Independent = "independent",
    }
}

attribute! {
    /// `variability` of a ScalarVariable.
    Variability {
        Constant = "constant",
        /// Set before initialization ends, constant afterwards.
        Fixed = "fixed",
        /// May be changed between steps.
        Tunable = "tunable",
        Discrete = "discrete",
        Continuous = "continuous",
    }
}

attribute! {
    /// `initial` of a ScalarVariable.
    Initial {
        Exact = "exact",
        Approx = "approx",
        Calculated = "calculated",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_value_reads_back_from_its_text_and_others_are_refused() {
        for c in [Causality::Parameter, Causality::CalculatedParameter, Causality::Input, Causality::Output, Causality::Local, Causality::Independent] {
            assert_eq!(Causality::parse(c.as_str()), Some(c));
        }
        for v in [Variability::Constant, Variability::Fixed, Variability::Tunable, Variability::Discrete, Variability::Continuous] {
            assert_eq!(Variability::parse(v.as_str()), Some(v));
        }
        assert_eq!(Initial::parse("calculated"), Some(Initial::Calculated));
        assert_eq!(Causality::parse("Output"), None);
        assert_eq!(Variability::parse(""), None);
    }
}

//! Dryden wind turbulence (WIND.md). Filled by the wind issue.

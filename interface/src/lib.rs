//! The controller <-> plant interface (see docs/interface.md).

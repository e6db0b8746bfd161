//! Integration tests of the roadsight library: one binary made of modules.

mod known_answers;
mod oracle;
mod properties;
mod readers;

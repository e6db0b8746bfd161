//! Integration tests of the roadsight library: one binary made of modules.
#![allow(clippy::unwrap_used, clippy::expect_used)]

mod es;
mod fuzz_corpus;
mod ga;
mod known_answers;
mod oracle;
mod placement;
mod properties;
mod readers;
mod schema;
mod site;

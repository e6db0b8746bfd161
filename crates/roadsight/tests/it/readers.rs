//! Reader fixtures shipped in tests/fixtures.

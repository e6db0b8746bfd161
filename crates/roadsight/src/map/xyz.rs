//! stub
use std::path::Path;
use super::PointCloud;
use crate::Result;
pub(crate) fn read(_path: &Path) -> Result<PointCloud> { todo!() }

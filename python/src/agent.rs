//! `aspire.agent`: the intentional agent's scenario runs, with the trace as Python data.

use pyo3::prelude::*;

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let _ = m;
    Ok(())
}

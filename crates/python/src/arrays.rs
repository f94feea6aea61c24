//! Reading NumPy arguments into preallocated Rust buffers and writing results
//! back as float64 arrays.
//!
//! Every argument is checked before any Rust algorithm sees it, so the
//! crates' length asserts can never fire from Python: a NumPy array must have
//! dtype float64 and the expected shape, a list or tuple must hold the
//! expected number of floats, and every entry must be finite. Each failure is
//! a `ValueError` naming the argument, the expected shape and what was given.

use numpy::{
    PyArray1, PyArray2, PyArrayDescrMethods, PyArrayMethods, PyUntypedArray, PyUntypedArrayMethods,
    dtype,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyByteArray, PyBytes, PyString};

/// Most entries read from a plain Python sequence (not a NumPy array) for
/// one argument: 1 048 576. A sequence is iterated, never sized by its
/// `__len__` (which may lie), and refused at the first entry past this.
pub const MAX_SEQUENCE_LEN: usize = 1 << 20;

/// `ValueError("{name}: expected {expected}, got {got}")`.
fn shape_error(name: &str, expected: &str, got: &str) -> PyErr {
    PyValueError::new_err(format!("{name}: expected {expected}, got {got}"))
}

fn shape_text(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        s => format!(
            "({})",
            s.iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// Checks that every entry is finite; the error names the argument and index.
pub fn check_finite(name: &str, v: &[f64]) -> PyResult<()> {
    match v.iter().position(|x| !x.is_finite()) {
        None => Ok(()),
        Some(i) => Err(PyValueError::new_err(format!(
            "{name}[{i}] is not finite ({:e})",
            v[i]
        ))),
    }
}

/// Checks that `x` is finite; the error names the argument.
pub fn check_scalar(name: &str, x: f64) -> PyResult<()> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(PyValueError::new_err(format!(
            "{name} is not finite ({x:e})"
        )))
    }
}

/// The floats of a list, tuple or other iterable `obj` (not a NumPy array),
/// at most `max` of them: the sequence is iterated, never sized by its
/// `__len__`, so a length that lies cannot size an allocation. An entry
/// that is not a float raises `ValueError` naming `name[i]`, with the
/// entry's own exception (e.g. from its `__float__`) as the cause.
pub fn read_floats(obj: &Bound<'_, PyAny>, name: &str, max: usize) -> PyResult<Vec<f64>> {
    let (v, more) = floats_upto(obj, name, max)?;
    if more {
        return Err(PyValueError::new_err(format!(
            "{name}: more than {max} entries (the limit for a sequence argument)"
        )));
    }
    Ok(v)
}

/// The first `max` floats of `obj` (as [`read_floats`]) and whether it
/// has more.
fn floats_upto(obj: &Bound<'_, PyAny>, name: &str, max: usize) -> PyResult<(Vec<f64>, bool)> {
    let py = obj.py();
    let not_a_sequence = || {
        PyValueError::new_err(format!(
            "{name}: expected a float64 array or a sequence of floats, got {}",
            type_name(obj)
        ))
    };
    if obj.is_instance_of::<PyString>()
        || obj.is_instance_of::<PyBytes>()
        || obj.is_instance_of::<PyByteArray>()
    {
        return Err(not_a_sequence());
    }
    let iter = obj.try_iter().map_err(|_| not_a_sequence())?;
    let mut v = Vec::new();
    for (i, x) in iter.enumerate() {
        if i >= max {
            return Ok((v, true));
        }
        let x = x?;
        let f: f64 = x.extract().map_err(|cause| {
            let e = PyValueError::new_err(format!(
                "{name}[{i}]: expected a float, got {}",
                type_name(&x)
            ));
            e.set_cause(py, Some(cause));
            e
        })?;
        v.push(f);
    }
    Ok((v, false))
}

/// Returns the array if `obj` is a NumPy array of dtype float64 and `shape`;
/// `None` if `obj` is not a NumPy array at all.
fn f64_array<'py>(
    obj: &Bound<'py, PyAny>,
    name: &str,
    shape: &[usize],
) -> PyResult<Option<Bound<'py, PyUntypedArray>>> {
    let Ok(arr) = obj.cast::<PyUntypedArray>() else {
        return Ok(None);
    };
    // the message is formatted only on a refusal: a good call allocates nothing here
    let expected = || format!("a float64 array of shape {}", shape_text(shape));
    let dt = arr.dtype();
    if !dt.is_equiv_to(&dtype::<f64>(obj.py())) {
        return Err(shape_error(name, &expected(), &format!("dtype {dt}")));
    }
    if arr.shape() != shape {
        return Err(shape_error(
            name,
            &expected(),
            &format!("shape {}", shape_text(arr.shape())),
        ));
    }
    Ok(Some(arr.clone()))
}

/// Copies a length-`dst.len()` float64 vector argument into `dst` (a
/// contiguous NumPy array through one short `Vec` of `dst.len()` floats, no
/// registered borrow; a strided view through a read-only borrow; a list or
/// tuple is converted).
pub fn read_vec(obj: &Bound<'_, PyAny>, name: &str, dst: &mut [f64]) -> PyResult<()> {
    let n = dst.len();
    // the common case first: a 1-D float64 array of the right length is
    // recognised by one type check (f64_array's dtype and shape checks are
    // for the refusal's message)
    if let Ok(arr) = obj.cast::<PyArray1<f64>>()
        && arr.len() == n
        && let Ok(v) = arr.to_vec()
    {
        dst.copy_from_slice(&v);
        return check_finite(name, dst);
    }
    if let Some(arr) = f64_array(obj, name, &[n])? {
        let arr = arr.cast::<PyArray1<f64>>()?;
        // a contiguous array is copied under the GIL without registering a
        // borrow (rust-numpy's borrow table costs more than the copy of a
        // few floats); a strided view goes through a read-only borrow
        match arr.to_vec() {
            Ok(v) => dst.copy_from_slice(&v),
            Err(_) => {
                let ro = arr.readonly();
                for (d, s) in dst.iter_mut().zip(ro.as_array().iter()) {
                    *d = *s;
                }
            }
        }
    } else {
        let (v, more) = floats_upto(obj, name, n)?;
        if more {
            return Err(shape_error(
                name,
                &format!("a float64 array of shape ({n},)"),
                &format!("a sequence of more than {n} entries"),
            ));
        }
        if v.len() != n {
            return Err(shape_error(
                name,
                &format!("a float64 array of shape ({n},)"),
                &format!("a sequence of length {}", v.len()),
            ));
        }
        dst.copy_from_slice(&v);
    }
    check_finite(name, dst)
}

/// A float64 vector argument of any length (for constructors: gains, levels).
pub fn read_any_vec(obj: &Bound<'_, PyAny>, name: &str) -> PyResult<Vec<f64>> {
    let v: Vec<f64> = if let Ok(arr) = obj.cast::<PyUntypedArray>() {
        let n = if arr.ndim() == 1 { arr.shape()[0] } else { 0 };
        let mut v = vec![0.0; n];
        read_vec(obj, name, &mut v)?;
        v
    } else {
        read_floats(obj, name, MAX_SEQUENCE_LEN)?
    };
    check_finite(name, &v)?;
    Ok(v)
}

/// Copies a `rows × cols` float64 matrix argument into `dst`, column-major.
pub fn read_matrix_col_major(
    obj: &Bound<'_, PyAny>,
    name: &str,
    rows: usize,
    cols: usize,
    dst: &mut [f64],
) -> PyResult<()> {
    let Some(arr) = f64_array(obj, name, &[rows, cols])? else {
        return Err(shape_error(
            name,
            &format!("a float64 array of shape ({rows}, {cols})"),
            &type_name(obj),
        ));
    };
    let arr = arr.cast::<PyArray2<f64>>()?.readonly();
    let view = arr.as_array();
    for ((r, c), x) in view.indexed_iter() {
        dst[c * rows + r] = *x;
    }
    check_finite(name, dst)
}

/// Checks that `out` can take a result of length `n`: a float64 array of
/// shape `(n,)` that is writeable and not borrowed. Call it before the call
/// changes any state, so that a bad `out` refuses the call whole.
pub fn check_out<'py>(out: &Bound<'py, PyAny>, n: usize) -> PyResult<Bound<'py, PyArray1<f64>>> {
    if f64_array(out, "out", &[n])?.is_none() {
        return Err(shape_error(
            "out",
            &format!("a float64 array of shape ({n},)"),
            &type_name(out),
        ));
    }
    let arr = out.cast::<PyArray1<f64>>()?;
    // a read-write borrow taken and released: the array is writeable now
    drop(
        arr.try_readwrite()
            .map_err(|e| PyValueError::new_err(format!("out: the array is not writeable ({e})")))?,
    );
    Ok(arr.clone())
}

/// Writes `src` into `out`, checked by [`check_out`] for `src.len()`.
pub fn write_out<'py>(out: &Bound<'py, PyArray1<f64>>, src: &[f64]) -> PyResult<()> {
    let mut rw = out
        .try_readwrite()
        .map_err(|e| PyValueError::new_err(format!("out: the array is not writeable ({e})")))?;
    let mut view = rw.as_array_mut();
    for (d, s) in view.iter_mut().zip(src) {
        *d = *s;
    }
    Ok(())
}

/// A new float64 vector.
pub fn vec_out<'py>(py: Python<'py>, v: &[f64]) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_slice(py, v)
}

/// A new C-ordered `rows × cols` float64 matrix from column-major data.
pub fn col_major_out<'py>(
    py: Python<'py>,
    rows: usize,
    cols: usize,
    data: &[f64],
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let mut row_major = vec![0.0; rows * cols];
    for c in 0..cols {
        for r in 0..rows {
            row_major[r * cols + c] = data[c * rows + r];
        }
    }
    row_major_out(py, rows, cols, &row_major)
}

/// A new C-ordered `rows × cols` float64 matrix from row-major data.
pub fn row_major_out<'py>(
    py: Python<'py>,
    rows: usize,
    cols: usize,
    data: &[f64],
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    // copied into one NumPy-allocated array: cheaper than handing a Vec
    // over (that creates a second Python object to own it)
    let a = numpy::ndarray::ArrayView2::from_shape((rows, cols), data)
        .map_err(|e| PyValueError::new_err(format!("internal shape error: {e}")))?;
    Ok(PyArray2::from_array(py, &a))
}

/// The Python type name of `obj`, for messages.
pub fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type()
        .name()
        .map(|n| format!("an object of type {n}"))
        .unwrap_or_else(|_| "an object of unknown type".to_owned())
}

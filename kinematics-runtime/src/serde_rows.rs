//! Matrices in `serde` as the math writes them (the `serde` feature): a
//! vector as the list of its entries, a matrix as the list of its rows, and
//! a rotation as its matrix's rows. (nalgebra's own `serde` writes the
//! column-major storage as one flat list, which reads as neither.) Used by
//! the value types' derives through `#[serde(with = "…")]`.

use core::fmt;
use core::marker::PhantomData;

use nalgebra::{RealField, Rotation3, SMatrix};
use serde::de::DeserializeOwned;
use serde::de::{DeserializeSeed, Error as _, SeqAccess, Visitor};
use serde::ser::SerializeSeq;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// The scalars the value types serialise (with the `serde` feature): any
/// `RealField + Copy` that serde writes and reads, `f32` and `f64` among
/// them.
pub trait SerdeScalar: RealField + Copy + Serialize + DeserializeOwned {}

impl<T: RealField + Copy + Serialize + DeserializeOwned> SerdeScalar for T {}

/// The other values the value types hold and serialise (a pose type, a
/// forward block).
pub trait SerdeValue: Serialize + DeserializeOwned {}

impl<T: Serialize + DeserializeOwned> SerdeValue for T {}

/// A matrix of `R` rows and `C` columns: a list of `R` entries when `C` is
/// 1, else of `R` rows of `C` entries.
pub(crate) fn serialize<T, S, const R: usize, const C: usize>(
    m: &SMatrix<T, R, C>,
    serializer: S,
) -> Result<S::Ok, S::Error>
where
    T: RealField + Copy + Serialize,
    S: Serializer,
{
    let mut seq = serializer.serialize_seq(Some(R))?;
    for r in 0..R {
        if C == 1 {
            seq.serialize_element(&m[(r, 0)])?;
        } else {
            seq.serialize_element(&Row(m, r))?;
        }
    }
    seq.end()
}

/// The inverse of [`serialize`]: a list of the wrong length is an error
/// that says which length was expected.
pub(crate) fn deserialize<'de, T, D, const R: usize, const C: usize>(
    deserializer: D,
) -> Result<SMatrix<T, R, C>, D::Error>
where
    T: RealField + Copy + Deserialize<'de>,
    D: Deserializer<'de>,
{
    deserializer.deserialize_seq(Rows::<T, R, C>(PhantomData))
}

/// Row `.1` of the matrix `.0`.
struct Row<'a, T, const R: usize, const C: usize>(&'a SMatrix<T, R, C>, usize);

impl<T: RealField + Copy + Serialize, const R: usize, const C: usize> Serialize
    for Row<'_, T, R, C>
{
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let mut seq = serializer.serialize_seq(Some(C))?;
        for c in 0..C {
            seq.serialize_element(&self.0[(self.1, c)])?;
        }
        seq.end()
    }
}

/// Reads the rows of an `R × C` matrix.
struct Rows<T, const R: usize, const C: usize>(PhantomData<T>);

impl<'de, T, const R: usize, const C: usize> Visitor<'de> for Rows<T, R, C>
where
    T: RealField + Copy + Deserialize<'de>,
{
    type Value = SMatrix<T, R, C>;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if C == 1 {
            write!(f, "a list of {R} numbers")
        } else {
            write!(f, "a list of {R} rows of {C} numbers")
        }
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Self::Value, A::Error> {
        let mut m = SMatrix::<T, R, C>::zeros();
        for r in 0..R {
            let read = if C == 1 {
                seq.next_element::<T>()?.map(|v| m[(r, 0)] = v)
            } else {
                seq.next_element_seed(RowInto { m: &mut m, r })?
            };
            if read.is_none() {
                return Err(A::Error::invalid_length(r, &self));
            }
        }
        if seq.next_element::<serde::de::IgnoredAny>()?.is_some() {
            return Err(A::Error::invalid_length(R + 1, &self));
        }
        Ok(m)
    }
}

/// Reads row `r` of a matrix into it.
struct RowInto<'m, T, const R: usize, const C: usize> {
    m: &'m mut SMatrix<T, R, C>,
    r: usize,
}

impl<'de, T, const R: usize, const C: usize> DeserializeSeed<'de> for RowInto<'_, T, R, C>
where
    T: RealField + Copy + Deserialize<'de>,
{
    type Value = ();

    fn deserialize<D: Deserializer<'de>>(self, deserializer: D) -> Result<(), D::Error> {
        deserializer.deserialize_seq(self)
    }
}

impl<'de, T, const R: usize, const C: usize> Visitor<'de> for RowInto<'_, T, R, C>
where
    T: RealField + Copy + Deserialize<'de>,
{
    type Value = ();

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "a row of {C} numbers")
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<(), A::Error> {
        for c in 0..C {
            match seq.next_element::<T>()? {
                Some(v) => self.m[(self.r, c)] = v,
                None => return Err(A::Error::invalid_length(c, &self)),
            }
        }
        if seq.next_element::<serde::de::IgnoredAny>()?.is_some() {
            return Err(A::Error::invalid_length(C + 1, &self));
        }
        Ok(())
    }
}

/// A rotation as its matrix's rows, for `#[serde(with = "…")]`.
pub(crate) mod rotation {
    use super::*;

    pub(crate) fn serialize<T, S>(r: &Rotation3<T>, serializer: S) -> Result<S::Ok, S::Error>
    where
        T: RealField + Copy + Serialize,
        S: Serializer,
    {
        super::serialize(r.matrix(), serializer)
    }

    /// The matrix as read, unchecked, as
    /// [`SpatialPose::new`](crate::SpatialPose::new) takes it.
    pub(crate) fn deserialize<'de, T, D>(deserializer: D) -> Result<Rotation3<T>, D::Error>
    where
        T: RealField + Copy + Deserialize<'de>,
        D: Deserializer<'de>,
    {
        super::deserialize(deserializer).map(Rotation3::from_matrix_unchecked)
    }
}

/// An array `[Option<A>; N]` as a list of `N` entries, each `null` or the
/// value, for `#[serde(with = "…")]` (serde derives arrays of a fixed
/// length only).
pub(crate) mod options {
    use super::*;

    pub(crate) fn serialize<A: Serialize, S: Serializer, const N: usize>(
        values: &[Option<A>; N],
        serializer: S,
    ) -> Result<S::Ok, S::Error> {
        let mut seq = serializer.serialize_seq(Some(N))?;
        for v in values {
            seq.serialize_element(v)?;
        }
        seq.end()
    }

    pub(crate) fn deserialize<'de, A, D, const N: usize>(
        deserializer: D,
    ) -> Result<[Option<A>; N], D::Error>
    where
        A: Deserialize<'de> + Copy,
        D: Deserializer<'de>,
    {
        deserializer.deserialize_seq(Entries::<A, N>(PhantomData))
    }

    struct Entries<A, const N: usize>(PhantomData<A>);

    impl<'de, A: Deserialize<'de> + Copy, const N: usize> Visitor<'de> for Entries<A, N> {
        type Value = [Option<A>; N];

        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            write!(f, "a list of {N} entries")
        }

        fn visit_seq<S: SeqAccess<'de>>(self, mut seq: S) -> Result<Self::Value, S::Error> {
            let mut values = [None; N];
            for (i, v) in values.iter_mut().enumerate() {
                match seq.next_element::<Option<A>>()? {
                    Some(entry) => *v = entry,
                    None => return Err(S::Error::invalid_length(i, &self)),
                }
            }
            if seq.next_element::<serde::de::IgnoredAny>()?.is_some() {
                return Err(S::Error::invalid_length(N + 1, &self));
            }
            Ok(values)
        }
    }
}

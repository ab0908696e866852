//! Typed indices, as naga's `Handle<T>`: an [`Id<T>`] is the position of a `T` in the network's
//! (or the graph's) list of them, and indexes that list directly (`net.roads[road_id]`), so an id
//! of one kind cannot index a list of another and nothing casts by hand.

use serde::{Serialize, Serializer};
use std::fmt;
use std::marker::PhantomData;
use std::ops::{Index, IndexMut};

/// The index of a `T` in its list.
pub struct Id<T> {
    index: u32,
    of: PhantomData<fn() -> T>,
}

impl<T> Id<T> {
    /// The id of the `index`th `T`. Lists are far below 2³² elements (the largest networks have
    /// millions); a larger index is a bug.
    pub fn new(index: usize) -> Self {
        Self {
            index: u32::try_from(index).expect("fewer than 2^32 elements"),
            of: PhantomData,
        }
    }

    /// The position in the list.
    pub fn index(self) -> usize {
        self.index as usize
    }
}

impl<T> Clone for Id<T> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<T> Copy for Id<T> {}

impl<T> PartialEq for Id<T> {
    fn eq(&self, other: &Self) -> bool {
        self.index == other.index
    }
}

impl<T> Eq for Id<T> {}

impl<T> PartialOrd for Id<T> {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl<T> Ord for Id<T> {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.index.cmp(&other.index)
    }
}

impl<T> std::hash::Hash for Id<T> {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        self.index.hash(state);
    }
}

/// The bare number, as messages and files print it.
impl<T> fmt::Display for Id<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.index.fmt(f)
    }
}

impl<T> fmt::Debug for Id<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let kind = std::any::type_name::<T>()
            .rsplit("::")
            .next()
            .unwrap_or("?");
        write!(f, "{kind}#{}", self.index)
    }
}

/// As its number.
impl<T> Serialize for Id<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_u32(self.index)
    }
}

impl<T> Index<Id<T>> for [T] {
    type Output = T;
    fn index(&self, id: Id<T>) -> &T {
        &self[id.index()]
    }
}

impl<T> IndexMut<Id<T>> for [T] {
    fn index_mut(&mut self, id: Id<T>) -> &mut T {
        &mut self[id.index()]
    }
}

impl<T> Index<Id<T>> for Vec<T> {
    type Output = T;
    fn index(&self, id: Id<T>) -> &T {
        &self[id.index()]
    }
}

impl<T> IndexMut<Id<T>> for Vec<T> {
    fn index_mut(&mut self, id: Id<T>) -> &mut T {
        &mut self[id.index()]
    }
}

/// A value for each element of a list of `T`s, indexed by their ids (naga's `HandleVec`): the side
/// tables the stages and writers keep about roads, lanes, Intersections, ..., so an id of one kind
/// cannot look up a table of another.
#[derive(Clone, Debug, PartialEq)]
pub struct IdVec<T, V> {
    values: Vec<V>,
    of: PhantomData<fn() -> T>,
}

impl<T, V: Clone> IdVec<T, V> {
    /// `value` for each of the `len` elements.
    pub fn filled(value: V, len: usize) -> Self {
        Self::from(vec![value; len])
    }
}

impl<T, V> IdVec<T, V> {
    pub fn len(&self) -> usize {
        self.values.len()
    }

    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// The values in id order.
    pub fn iter(&self) -> std::slice::Iter<'_, V> {
        self.values.iter()
    }

    pub fn into_vec(self) -> Vec<V> {
        self.values
    }
}

/// The `k`th value belongs to the `k`th element.
impl<T, V> From<Vec<V>> for IdVec<T, V> {
    fn from(values: Vec<V>) -> Self {
        Self {
            values,
            of: PhantomData,
        }
    }
}

impl<T, V> IntoIterator for IdVec<T, V> {
    type Item = V;
    type IntoIter = std::vec::IntoIter<V>;
    fn into_iter(self) -> Self::IntoIter {
        self.values.into_iter()
    }
}

impl<'a, T, V> IntoIterator for &'a IdVec<T, V> {
    type Item = &'a V;
    type IntoIter = std::slice::Iter<'a, V>;
    fn into_iter(self) -> Self::IntoIter {
        self.values.iter()
    }
}

impl<T, V> Index<Id<T>> for IdVec<T, V> {
    type Output = V;
    fn index(&self, id: Id<T>) -> &V {
        &self.values[id.index()]
    }
}

impl<T, V> IndexMut<Id<T>> for IdVec<T, V> {
    fn index_mut(&mut self, id: Id<T>) -> &mut V {
        &mut self.values[id.index()]
    }
}

/// The ids of a list's elements, in order.
pub fn ids<T>(list: &[T]) -> impl DoubleEndedIterator<Item = Id<T>> + ExactSizeIterator {
    (0..list.len()).map(Id::new)
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Road;

    #[test]
    fn an_id_indexes_its_list_and_prints_its_number() {
        let roads = vec![Road, Road, Road];
        let id = Id::<Road>::new(2);
        assert!(std::ptr::eq(&roads[id], &roads[2]));
        assert_eq!(id.to_string(), "2");
        assert_eq!(format!("{id:?}"), "Road#2");
        assert_eq!(serde_json::to_string(&id).unwrap(), "2");
        assert_eq!(ids(&roads).map(Id::index).collect::<Vec<_>>(), [0, 1, 2]);
        assert!(Id::<Road>::new(1) < id);
    }

    #[test]
    fn a_side_table_is_indexed_by_the_ids_of_its_list() {
        let mut lanes_per_road: IdVec<Road, u8> = IdVec::filled(0, 3);
        lanes_per_road[Id::new(1)] += 2;
        assert_eq!(
            lanes_per_road.iter().copied().collect::<Vec<_>>(),
            [0, 2, 0]
        );
        assert_eq!(lanes_per_road.len(), 3);
    }
}

//! Analysis of the lowered rules before any instance exists.
//!
//! - [`safety`]: every variable bound, or an error naming every unsafe one;
//! - [`unused`]: with `Config::drop_unused`, the rules nothing can observe;
//! - [`order`]: gringo's dependency analysis, which decides the units the grounder
//!   instantiates one after the other and what each reads as complete;
//! - [`depgraph`]: the strongly connected components `order` needs, in gringo's order.

pub(crate) mod depgraph;
pub(crate) mod order;
pub(crate) mod safety;
pub(crate) mod unused;

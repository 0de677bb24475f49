// Type-list arithmetic that builds the registry's models from the effect
// list (law_registry.hpp): concatenation, the power set, and the nested
// loops over springs, damper subsets, contact ends and body-effect subsets.
#pragma once

#include "veridem/contact/contact_end.hpp"
#include "veridem/contact/effect.hpp"
#include "veridem/contact/model.hpp"

namespace veridem {

namespace detail {
template <class... Lists> struct ConcatImpl {
  using type = TypeList<>;
};
template <class... A> struct ConcatImpl<TypeList<A...>> {
  using type = TypeList<A...>;
};
template <class... A, class... B, class... Rest> struct ConcatImpl<TypeList<A...>, TypeList<B...>, Rest...> {
  using type = typename ConcatImpl<TypeList<A..., B...>, Rest...>::type;
};

template <class X, class... E> TypeList<X, E...> prepend(TypeList<E...>);

template <class List> struct PowerSetImpl;
template <> struct PowerSetImpl<TypeList<>> {
  using type = TypeList<TypeList<>>;
};
// The subsets without the first element, then the same subsets with it.
template <class First, class... Rest> struct PowerSetImpl<TypeList<First, Rest...>> {
  template <class... Subsets> static TypeList<Subsets..., decltype(prepend<First>(Subsets{}))...> with(TypeList<Subsets...>);
  using type = decltype(with(typename PowerSetImpl<TypeList<Rest...>>::type{}));
};
}  // namespace detail

template <class... Lists> using Concat = typename detail::ConcatImpl<Lists...>::type;
template <class List> using PowerSet = typename detail::PowerSetImpl<List>::type;

namespace detail {
template <class Dampers> struct EndsFor {
  using type = TypeList<EndAtZeroOverlap, EndAtZeroForce>;
};
template <> struct EndsFor<TypeList<>> {
  using type = TypeList<EndAtZeroOverlap>;  // without a damper the force end changes nothing
};

template <class Spring, class Dampers, class End, class Bodies> struct MakeModel;
template <class Spring, class... D, class End, class... B> struct MakeModel<Spring, TypeList<D...>, End, TypeList<B...>> {
  using type = Model<ContactLaw<End, Spring, D...>, B...>;
};

template <class S, class D, class End, class BodySets> struct OverBodies;
template <class S, class D, class End, class... B> struct OverBodies<S, D, End, TypeList<B...>> {
  using type = TypeList<typename MakeModel<S, D, End, B>::type...>;
};
template <class S, class D, class Ends, class BodySets> struct OverEnds;
template <class S, class D, class... E, class BodySets> struct OverEnds<S, D, TypeList<E...>, BodySets> {
  using type = Concat<typename OverBodies<S, D, E, BodySets>::type...>;
};
template <class S, class DamperSets, class BodySets> struct OverDampers;
template <class S, class... D, class BodySets> struct OverDampers<S, TypeList<D...>, BodySets> {
  using type = Concat<typename OverEnds<S, D, typename EndsFor<D>::type, BodySets>::type...>;
};
template <class Springs, class DamperSets, class BodySets> struct OverSprings;
template <class... S, class DamperSets, class BodySets> struct OverSprings<TypeList<S...>, DamperSets, BodySets> {
  using type = Concat<typename OverDampers<S, DamperSets, BodySets>::type...>;
};
}  // namespace detail

}  // namespace veridem

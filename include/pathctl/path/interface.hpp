// SPDX-License-Identifier: MIT
// pathctl - the path interface the laws use, checked at compile time.
//
// Every law accepts any path type that offers the queries of Polyline it
// uses (docs/concepts.md, "The path interface"):
//   every law:  empty(), length(), direction(), at(s, segment hint),
//               project(point, hint, params)
//   Pbr also:   size(), vertex(i)   (its offset path is built from vertices)
// Optional, used when present: id() (a changed path resets the state),
// project_point(), curvature_at(), curvature_rate_at().
//
// A law's step instantiates detail::PathInterface<Path, S, ...> first; each
// missing member fails one static_assert that names it, before any error
// from inside the law.
#pragma once

#include <type_traits>
#include <utility>

#include "pathctl/core/types.hpp"
#include "pathctl/path/polyline.hpp"

namespace pathctl {
namespace detail {

template <class P, class = void>
struct path_has_empty : std::false_type {};
template <class P>
struct path_has_empty<P, std::void_t<decltype(static_cast<bool>(std::declval<const P&>().empty()))>>
    : std::true_type {};

template <class P, class S, class = void>
struct path_has_length : std::false_type {};
template <class P, class S>
struct path_has_length<P, S, std::void_t<decltype(static_cast<S>(std::declval<const P&>().length()))>>
    : std::true_type {};

template <class P, class = void>
struct path_has_direction : std::false_type {};
template <class P>
struct path_has_direction<P, std::void_t<decltype(static_cast<Direction>(std::declval<const P&>().direction()))>>
    : std::true_type {};

template <class P, class S, class = void>
struct path_has_at : std::false_type {};
template <class P, class S>
struct path_has_at<P, S, std::void_t<decltype(std::declval<const P&>().at(std::declval<S>(), std::declval<Index>()))>>
    : std::true_type {};

template <class P, class S, class = void>
struct path_has_project : std::false_type {};
template <class P, class S>
struct path_has_project<P, S,
                        std::void_t<decltype(std::declval<const P&>().project(
                            std::declval<const Vec2<S>&>(), std::declval<ProjectionHint<S>&>(),
                            std::declval<const ProjectionParams<S>&>()))>> : std::true_type {};

template <class P, class = void>
struct path_has_size : std::false_type {};
template <class P>
struct path_has_size<P, std::void_t<decltype(static_cast<Index>(std::declval<const P&>().size()))>>
    : std::true_type {};

template <class P, class = void>
struct path_has_vertex : std::false_type {};
template <class P>
struct path_has_vertex<P, std::void_t<decltype(std::declval<const P&>().vertex(std::declval<Index>()))>>
    : std::true_type {};

/// The path interface of a law over scalar S (docs/concepts.md, "The path
/// interface"); `Vertices` adds size() and vertex(i) (Pbr). Instantiating
/// it fails one static_assert per missing member, naming it; `ok` is true
/// when every member is there.
template <class Path, class S, bool Vertices = false>
struct PathInterface {
  static_assert(path_has_empty<Path>::value,
                "pathctl: the path type needs `bool empty() const` (docs/concepts.md, \"The path interface\")");
  static_assert(path_has_length<Path, S>::value,
                "pathctl: the path type needs `S length() const` [m] (docs/concepts.md, \"The path interface\")");
  static_assert(path_has_direction<Path>::value,
                "pathctl: the path type needs `Direction direction() const` (docs/concepts.md, \"The path "
                "interface\")");
  static_assert(path_has_at<Path, S>::value,
                "pathctl: the path type needs `PathPoint<S> at(S s, Index segment_hint) const` (docs/concepts.md, "
                "\"The path interface\")");
  static_assert(path_has_project<Path, S>::value,
                "pathctl: the path type needs `Projection<S> project(const Vec2<S>&, ProjectionHint<S>&, const "
                "ProjectionParams<S>&) const` (docs/concepts.md, \"The path interface\")");
  static_assert(!Vertices || path_has_size<Path>::value,
                "pathctl: Pbr needs the path's `Index size() const` (vertex count; docs/concepts.md, \"The path "
                "interface\")");
  static_assert(!Vertices || path_has_vertex<Path>::value,
                "pathctl: Pbr needs the path's `PathPoint<S> vertex(Index i) const` (docs/concepts.md, \"The path "
                "interface\")");
  /// True when the path type has every member the law needs.
  static constexpr bool ok = path_has_empty<Path>::value && path_has_length<Path, S>::value &&
                             path_has_direction<Path>::value && path_has_at<Path, S>::value &&
                             path_has_project<Path, S>::value &&
                             (!Vertices || (path_has_size<Path>::value && path_has_vertex<Path>::value));
};

}  // namespace detail
}  // namespace pathctl

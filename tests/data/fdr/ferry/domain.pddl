; A ferry carries cars between ports, one at a time. Written for utamp's translation tests:
; a type hierarchy, a constant, a variable written right after a predicate name (as some
; IPC files do), and a negative precondition on an atom of a many-valued variable.
(define (domain ferry)
  (:requirements :strips :typing :negative-preconditions)
  (:types place vehicle - object port - place car - vehicle)
  (:constants dock - port)
  (:predicates (at-ferry ?p - place) (at ?c - car ?p - place) (on ?c - car) (empty-ferry)
               (closed ?p - place))
  (:action sail
    :parameters (?from ?to - place)
    :precondition (and (at-ferry ?from) (not (at-ferry ?to)) (not (closed ?to)))
    :effect (and (at-ferry ?to) (not (at-ferry ?from))))
  (:action board
    :parameters (?c - car ?p - place)
    :precondition (and (at?c ?p) (at-ferry ?p) (empty-ferry))
    :effect (and (on ?c) (not (at ?c ?p)) (not (empty-ferry))))
  (:action debark
    :parameters (?c - car ?p - place)
    :precondition (and (on ?c) (at-ferry ?p))
    :effect (and (at ?c ?p) (empty-ferry) (not (on ?c))))
  (:action close-dock
    :parameters ()
    :precondition (and (at-ferry dock))
    :effect (and (closed dock))))

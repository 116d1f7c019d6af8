;; Multi-robot grid visiting: robots may not enter an occupied cell (a negative fluent
;; precondition) nor a wall (a negative static one). Written for utamp.
(define (domain visitall)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types cell robot)
  (:predicates (at ?r - robot ?c - cell) (occupied ?c - cell) (visited ?c - cell)
               (adjacent ?a ?b - cell) (wall ?c - cell))
  (:action move
    :parameters (?r - robot ?from ?to - cell)
    :precondition (and (at ?r ?from) (adjacent ?from ?to) (not (= ?from ?to))
                       (not (occupied ?to)) (not (wall ?to)))
    :effect (and (not (at ?r ?from)) (not (occupied ?from)) (at ?r ?to) (occupied ?to)
                 (visited ?to))))

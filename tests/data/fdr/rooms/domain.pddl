; A robot moves between rooms and may forget where a box is: "forget" deletes an atom of a
; many-valued variable without requiring it, which Fast Downward's translator writes as a
; conditional effect. Written for utamp's translation tests.
(define (domain rooms)
  (:requirements :strips :typing)
  (:types room box)
  (:predicates (robot-at ?r - room) (box-at ?b - box ?r - room) (holding ?b - box)
               (handfree) (door ?a ?b - room) (known ?b - box))
  (:action move
    :parameters (?a ?b - room)
    :precondition (and (robot-at ?a) (door ?a ?b))
    :effect (and (robot-at ?b) (not (robot-at ?a))))
  (:action pick
    :parameters (?x - box ?r - room)
    :precondition (and (robot-at ?r) (box-at ?x ?r) (handfree))
    :effect (and (holding ?x) (not (box-at ?x ?r)) (not (handfree))))
  (:action drop
    :parameters (?x - box ?r - room)
    :precondition (and (robot-at ?r) (holding ?x))
    :effect (and (box-at ?x ?r) (handfree) (not (holding ?x)) (known ?x)))
  (:action forget
    :parameters (?x - box ?r - room)
    :precondition (and (robot-at ?r) (known ?x))
    :effect (and (not (box-at ?x ?r)) (not (known ?x)))))

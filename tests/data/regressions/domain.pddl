(define (domain d) (:requirements :strips)
 (:predicates (p) (q))
 (:action a :parameters () :precondition (p) :effect (and (q) (not (p)))))

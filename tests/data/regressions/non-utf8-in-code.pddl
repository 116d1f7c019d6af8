(define (problem x) (:domain d)
 (:init (pÿ)) (:goal (q)))

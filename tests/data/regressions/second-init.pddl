(define (problem x) (:domain d) (:init (p)) (:init (q)) (:goal (q)))

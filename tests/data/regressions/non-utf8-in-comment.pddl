(define (problem x) (:domain d) ; cafÃ© ÿ
 (:init (p)) (:goal (q)))

(define (problem logistics-3-2-6-3) (:domain logistics)
  (:objects c1 c2 c3 - city c1-l1 c1-l2 c2-l1 c2-l2 c3-l1 c3-l2 - location c1-ap c2-ap c3-ap - airport t1 t2 t3 - truck a1 - airplane p1 p2 p3 p4 p5 p6 - package)
  (:init (in-city c1-ap c1) (in-city c1-l1 c1) (in-city c1-l2 c1) (at t1 c1-l1) (in-city c2-ap c2) (in-city c2-l1 c2) (in-city c2-l2 c2) (at t2 c2-l1) (in-city c3-ap c3) (in-city c3-l1 c3) (in-city c3-l2 c3) (at t3 c3-l2) (at a1 c3-ap) (at p1 c3-l1) (at p2 c1-ap) (at p3 c2-l1) (at p4 c2-ap) (at p5 c3-l1) (at p6 c3-l2))
  (:goal (and (at p1 c1-l1) (at p2 c3-l1) (at p3 c3-l2) (at p4 c2-ap) (at p5 c3-l2) (at p6 c3-l1))))

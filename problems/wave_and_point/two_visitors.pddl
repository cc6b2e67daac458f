; Two visitors: Ada is shown the lift and the stairs, Bob is greeted and asked to wait.
(define (problem two_visitors)
  (:domain wave_and_point)
  (:objects
    ada bob - person
    lift stairs - landmark)
  (:init (hand-down))
  (:goal (and (shown ada lift) (shown ada stairs) (asked-to-wait bob) (hand-down))))

; One visitor, shown the exit; the hand ends down.
(define (problem one_visitor)
  (:domain wave_and_point)
  (:objects
    visitor - person
    exit - landmark)
  (:init (hand-down))
  (:goal (and (shown visitor exit) (hand-down))))

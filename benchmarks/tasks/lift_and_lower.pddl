(define (problem lift_once)
  (:domain lift_and_lower)
  (:init (hand-low))
  (:goal (done)))

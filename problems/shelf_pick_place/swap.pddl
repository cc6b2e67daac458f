; The cup (table, left) and the can (low shelf board) change places; one of them must wait on
; a buffer place (table-right or shelf-high), which the planner chooses.
(define (problem swap)
  (:domain shelf_pick_place)
  (:objects
    cup can - item
    table-left table-right shelf-low shelf-high - place)
  (:init
    (hand-empty) (hand-home)
    (at cup table-left) (at can shelf-low)
    (free table-right) (free shelf-high))
  (:goal (and (at cup shelf-low) (at can table-left) (hand-home))))

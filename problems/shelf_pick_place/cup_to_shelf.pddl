; A cup on the left of the table goes to the low shelf board.
(define (problem cup_to_shelf)
  (:domain shelf_pick_place)
  (:objects
    cup - item
    table-left table-right shelf-low shelf-high - place)
  (:init
    (hand-empty) (hand-home)
    (at cup table-left)
    (free table-right) (free shelf-low) (free shelf-high))
  (:goal (and (at cup shelf-low) (hand-home))))

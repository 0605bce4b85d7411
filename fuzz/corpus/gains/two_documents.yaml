--- 
controller: {type: pid}
--- 
observer: {type: none}

(function(){'use strict';
window.addEventListener('error',function(e){document.documentElement.setAttribute('data-js-error',String(e.message));});
function setup(root){
 var frames=JSON.parse(root.querySelector('script.frames').textContent);
 var xs=JSON.parse(root.querySelector('script.cursor-x').textContent);
 var img=root.querySelector('.stage img'),slider=root.querySelector('input.slider');
 var button=root.querySelector('button.play'),speed=root.querySelector('select.speed');
 var readout=root.querySelector('.readout'),cursor=root.querySelector('.cursor');
 var dt=parseFloat(root.getAttribute('data-dt')),interval=parseFloat(root.getAttribute('data-interval'));
 var xlo=parseFloat(root.getAttribute('data-x-lo')),xhi=parseFloat(root.getAttribute('data-x-hi'));
 var al=parseFloat(root.getAttribute('data-area-left')),aw=parseFloat(root.getAttribute('data-area-width'));
 var at=parseFloat(root.getAttribute('data-area-top')),ah=parseFloat(root.getAttribute('data-area-height'));
 var i=0,timer=null;
 slider.max=String(frames.length-1);
 if(cursor){cursor.style.top=(100*at)+'%';cursor.style.height=(100*ah)+'%';}
 function show(k){i=(k+frames.length)%frames.length;img.src=frames[i];slider.value=String(i);
  var t=i*dt;readout.textContent='t = '+t.toFixed(2)+' s   frame '+(i+1)+' / '+frames.length;
  if(cursor){var f=Math.min(Math.max((xs[i]-xlo)/(xhi-xlo),0),1);cursor.style.left=(100*(al+f*aw))+'%';}
  root.setAttribute('data-frame',String(i));}
 function tick(){show(i+1);timer=setTimeout(tick,interval/parseFloat(speed.value));}
 function play(){if(timer===null){button.textContent='Pause';timer=setTimeout(tick,interval/parseFloat(speed.value));}}
 function pause(){if(timer!==null){clearTimeout(timer);timer=null;}button.textContent='Play';}
 button.addEventListener('click',function(){if(timer===null)play();else pause();});
 slider.addEventListener('input',function(){pause();show(parseInt(slider.value,10));});
 root.player={show:show,play:play,pause:pause,step:function(d){pause();show(i+d);},playing:function(){return timer!==null;}};
 show(0);
 if(location.hash.indexOf('autoplay')>=0)play();
}
var players=document.querySelectorAll('.player');
for(var k=0;k<players.length;k++)setup(players[k]);
document.addEventListener('keydown',function(e){
 var tag=e.target&&e.target.tagName;if(tag==='SELECT'||tag==='TEXTAREA'||!players.length)return;
 var p=players[0].player;
 if(e.key==='ArrowRight'){p.step(1);e.preventDefault();}
 else if(e.key==='ArrowLeft'){p.step(-1);e.preventDefault();}
 else if(e.key===' '&&tag!=='BUTTON'){if(p.playing())p.pause();else p.play();e.preventDefault();}
});
})();
